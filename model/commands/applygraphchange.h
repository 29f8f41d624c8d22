#pragma once

#include "model/commands/commandid.h"
#include "model/graphchange.h"

#include <QUndoCommand>

#include <optional>

namespace nereid {

class Document;

/// Composes two changes made one after the other when both only replace the same set of balls
/// (a drag step after a drag step): the first's `before` with the second's `after`. Otherwise
/// nullopt.
std::optional<GraphChange> composeReplacements(const GraphChange &first, const GraphChange &second);

/// Whether every entry of \a change replaces a ball by an equal one.
bool isNoOpChange(const GraphChange &change);

/// The one undo command behind every edit: applies a GraphChange to the document's scene on
/// redo and reverts it on undo. Commands pushed with the same merge key (>= 0) that replace the
/// same balls merge, so a whole drag is one undo step; a merge back to the start is obsolete.
class ApplyGraphChange : public QUndoCommand
{
public:
    /// \a alreadyApplied: the document applied the change already (it checked it with the
    /// scene), so the first redo() that QUndoStack::push() makes does nothing.
    ApplyGraphChange(Document *document,
                     GraphChange change,
                     const QString &text,
                     int mergeKey = -1,
                     bool alreadyApplied = false,
                     QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override { return static_cast<int>(CommandId::ApplyGraphChange); }
    bool mergeWith(const QUndoCommand *other) override;

    const GraphChange &change() const { return m_change; }
    int mergeKey() const { return m_mergeKey; }

private:
    Document *m_document;
    GraphChange m_change;
    int m_mergeKey;
    bool m_skipRedo;
};

} // namespace nereid
