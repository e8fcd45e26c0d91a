// The protocol's words for people, in one place: a block's one-line summary, the place of a run
// in the session, and the name of an edit for Edit > Undo.
//
// Plain functions; UI thread (QString).
#pragma once

#include <QString>
#include <optional>

#include "engine/model/protocol.h"

namespace kjosim::ui {

/// "3 × 10 reps, rest 60 s (hold)", with the progression when there is one.
QString blockSummary(const ProtocolBlock& block);
/// "Block 2 of 3 (Seated extension) · set 1 of 3 · rep 4 of 10 · block 1:20 left · session
/// 12:05 left"; "Rest after set 2 …", "Moving into set 3 …", "Approach", "Session ended".
QString placeText(const ProtocolPlan& plan, const ProtocolPlace& place);
/// The same in short, for the strip above the charts: "Block 2 of 3 · set 1 of 3, rep 4 of 10 ·
/// 1:20 / 12:05 left" (the block's time left, then the session's).
QString placeShortText(const ProtocolPlan& plan, const ProtocolPlace& place);
/// What an edit of the protocol did, for Edit > Undo: "Add block Slow CPM", "Sets of block 2
/// 3 → 4", "Run the protocol", ...; "" when nothing differs.
QString protocolEditWords(const std::optional<ProtocolSpec>& before,
                          const std::optional<ProtocolSpec>& after);

}  // namespace kjosim::ui
