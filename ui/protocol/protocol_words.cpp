#include "ui/protocol/protocol_words.h"

#include <QCoreApplication>

#include "engine/schema/schema.h"
#include "ui/widgets/labels.h"

namespace kjosim::ui {

namespace {
QString text(const std::string& s) {
  return QString::fromStdString(s);
}
/// A rest or a move in words ("rest after set 2 of 3", "move into set 3 of 3", "end of set 3 of
/// 3": the move out of it, ProtocolPlace::into_set); "" in an exercise.
QString betweenSetsWords(const ProtocolPlace& place, int n_sets) {
  if (place.phase == ProtocolPhase::Rest)
    return QCoreApplication::translate("ProtocolWords", "rest after set %1 of %2")
        .arg(place.set + 1)
        .arg(n_sets);
  if (place.phase == ProtocolPhase::Move) {
    const QString words =
        place.into_set ? QCoreApplication::translate("ProtocolWords", "move into set %1 of %2")
                       : QCoreApplication::translate("ProtocolWords", "end of set %1 of %2");
    return words.arg(place.set + 1).arg(n_sets);
  }
  return {};
}
QString blockName(const ProtocolBlock& b) {
  return text(b.name.empty() ? b.exercise.name : b.name);
}
}  // namespace

QString blockSummary(const ProtocolBlock& b) {
  QString s = QCoreApplication::translate("ProtocolWords", "%1 × %2 reps").arg(b.sets).arg(b.reps);
  if (b.sets > 1) {
    const QString rest = b.rest == RestMode::Hold
                             ? QCoreApplication::translate("ProtocolWords", "hold")
                             : QCoreApplication::translate("ProtocolWords", "return to rest");
    s += QCoreApplication::translate("ProtocolWords", ", rest %L1 s (%2)")
             .arg(b.rest_s, 0, 'g', 4)
             .arg(rest);
  }
  if (b.speed_first_percent != 100.0 || b.speed_last_percent != 100.0)
    s += QCoreApplication::translate("ProtocolWords", ", speed %L1–%L2 %")
             .arg(b.speed_first_percent)
             .arg(b.speed_last_percent);
  if (b.range_step_deg != 0.0)
    s += QCoreApplication::translate("ProtocolWords", ", +%L1° a set up to %L2°")
             .arg(b.range_step_deg)
             .arg(b.range_max_deg);
  return s;
}

QString placeText(const ProtocolPlan& plan, const ProtocolPlace& place) {
  const int n_blocks = static_cast<int>(plan.blocks().size());
  if (place.block < 0) {
    if (place.session_left_s <= 0.0)
      return QCoreApplication::translate("ProtocolWords", "Session ended");
    return QCoreApplication::translate("ProtocolWords", "Approach · session %1 left")
        .arg(text(clockText(place.session_left_s)));
  }
  const ProtocolBlockPlan& block = plan.blocks()[static_cast<std::size_t>(place.block)];
  const int n_sets = static_cast<int>(block.sets.size());
  QString where = betweenSetsWords(place, n_sets);
  if (where.isEmpty()) {
    const long long reps = place.set >= 0 && place.set < n_sets
                               ? block.sets[static_cast<std::size_t>(place.set)].reps
                               : 0;
    where = QCoreApplication::translate("ProtocolWords", "set %1 of %2 · rep %3 of %4")
                .arg(place.set + 1)
                .arg(n_sets)
                .arg(place.rep + 1)
                .arg(reps);
  }
  return QCoreApplication::translate("ProtocolWords",
                                     "Block %1 of %2 (%3) · %4 · block %5 left · session %6 left")
      .arg(place.block + 1)
      .arg(n_blocks)
      .arg(text(block.name))
      .arg(where)
      .arg(text(clockText(place.block_left_s)))
      .arg(text(clockText(place.session_left_s)));
}

QString placeShortText(const ProtocolPlan& plan, const ProtocolPlace& place) {
  if (place.block < 0) return placeText(plan, place);
  const ProtocolBlockPlan& block = plan.blocks()[static_cast<std::size_t>(place.block)];
  const int n_sets = static_cast<int>(block.sets.size());
  QString where = betweenSetsWords(place, n_sets);
  if (where.isEmpty())
    where = QCoreApplication::translate("ProtocolWords", "set %1 of %2, rep %3")
                .arg(place.set + 1)
                .arg(n_sets)
                .arg(place.rep + 1);
  return QCoreApplication::translate("ProtocolWords", "Block %1 of %2 · %3 · %4 / %5 left")
      .arg(place.block + 1)
      .arg(plan.blocks().size())
      .arg(where, text(clockText(place.block_left_s)), text(clockText(place.session_left_s)));
}

QString protocolEditWords(const std::optional<ProtocolSpec>& before,
                          const std::optional<ProtocolSpec>& after) {
  if (!before && !after) return {};
  if (!before) return QCoreApplication::translate("ProtocolWords", "Run the protocol");
  if (!after)
    return QCoreApplication::translate("ProtocolWords", "Run the exercise instead of the protocol");
  const auto& a = before->blocks;
  const auto& b = after->blocks;
  if (before->name != after->name)
    return QCoreApplication::translate("ProtocolWords", "Protocol name");
  if (b.size() > a.size()) {
    std::size_t i = 0;
    while (i < a.size() && blockName(a[i]) == blockName(b[i])) ++i;
    return QCoreApplication::translate("ProtocolWords", "Add block %1").arg(blockName(b[i]));
  }
  if (b.size() < a.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i >= b.size() || blockName(a[i]) != blockName(b[i]))
        return QCoreApplication::translate("ProtocolWords", "Remove block %1").arg(blockName(a[i]));
    }
  }
  const FieldIndex<ProtocolBlock>& index = FieldIndex<ProtocolBlock>::get();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (blockName(a[i]) != blockName(b[i]) && i + 1 < a.size() &&
        blockName(a[i]) == blockName(b[i + 1])) {
      return QCoreApplication::translate("ProtocolWords", "Move block %1 up").arg(blockName(b[i]));
    }
    for (const FieldEntry& e : index.entries()) {
      if (index.same(a[i], b[i], e)) continue;
      return QCoreApplication::translate("ProtocolWords", "%1 of block %2: %3 → %4")
          .arg(fieldLabel(text(e.path), "protocol."))
          .arg(i + 1)
          .arg(text(index.text(a[i], e)))
          .arg(text(index.text(b[i], e)));
    }
    if (a[i].exercise_ref != b[i].exercise_ref)
      return QCoreApplication::translate("ProtocolWords", "Exercise of block %1").arg(i + 1);
  }
  return {};
}

}  // namespace kjosim::ui
