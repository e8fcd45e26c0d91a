#include "engine/schema/problem.h"

#include <cmath>
#include <cstdio>

#include "engine/schema/schema.h"

namespace kjosim {

std::string printableText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t start = i;
    const std::optional<char32_t> c = decodeCharacter(text, i);
    char code[16];
    if (!c) {
      std::snprintf(code, sizeof code, "\\x{%02X}", static_cast<unsigned char>(text[start]));
      out += code;
    } else if (isForbiddenCharacter(*c)) {
      std::snprintf(code, sizeof code, "\\u{%X}", static_cast<unsigned>(*c));
      out += code;
    } else {
      out.append(text, start, i - start);
    }
  }
  return out;
}

bool checkRunTime(FieldProblems& out, const std::string& path, double t_s, double duration_s,
                  bool continuous) {
  if (std::isfinite(t_s) && t_s >= 0.0 && (continuous || t_s <= duration_s)) return true;
  out.push_back({path,
                 "t_s must be within the run, 0 to " +
                     (continuous ? std::string("any time") : formatNumber(duration_s) + " s"),
                 formatNumber(t_s) + " s"});
  return false;
}

std::string FieldProblem::message() const {
  return value.empty() ? rule : rule + " (" + value_label + " " + value + ")";
}

std::string FieldProblem::str() const {
  return printableText(path.empty() ? message() : path + ": " + message());
}

std::string FieldProblem::section() const {
  return path.substr(0, path.find('.'));
}

FieldProblems problemsUnder(const FieldProblems& problems, std::string_view section) {
  FieldProblems out;
  for (const FieldProblem& p : problems) {
    if (p.path == section) {
      out.push_back(p);
      out.back().path.clear();
    } else if (p.path.size() > section.size() && p.path.compare(0, section.size(), section) == 0 &&
               p.path[section.size()] == '.') {
      out.push_back(p);
      out.back().path.erase(0, section.size() + 1);
    }
  }
  return out;
}

void appendUnder(FieldProblems& out, const FieldProblems& problems, std::string_view section) {
  for (FieldProblem p : problems) {
    if (!section.empty())
      p.path = p.path.empty() ? std::string(section) : std::string(section) + "." + p.path;
    out.push_back(std::move(p));
  }
}

std::string joinProblems(const FieldProblems& problems, std::string_view separator) {
  std::string all;
  for (const FieldProblem& p : problems) {
    if (!all.empty()) all += separator;
    all += p.str();
  }
  return all;
}

std::string Problem::str() const {
  std::string s = file;
  if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
  return printableText(s + (s.empty() ? "" : ": ") + what);
}

Problem inFile(const FieldProblem& problem, const std::string& file, std::string_view prefix) {
  std::string where = problem.path;
  if (!prefix.empty())
    where = where.empty() ? std::string(prefix) : std::string(prefix) + "." + where;
  return {file, std::move(where), problem.message()};
}

}  // namespace kjosim
