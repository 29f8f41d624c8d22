#pragma once

namespace nereid {

/// Ids of the undo commands, for QUndoCommand::id() and mergeWith(). Keep sorted.
enum class CommandId {
    ApplyGraphChange = 1,
    SetPreserveVolume = 2,
};

} // namespace nereid
