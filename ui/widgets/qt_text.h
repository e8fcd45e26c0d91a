// std::string and std::string_view (UTF-8, as the engine holds text) to QString: the one
// conversion the ui uses. Plain functions, any thread.
#pragma once

#include <QString>
#include <string>
#include <string_view>

namespace kjosim::ui {

inline QString qs(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}
inline QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace kjosim::ui
