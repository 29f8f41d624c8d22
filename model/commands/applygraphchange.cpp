#include "model/commands/applygraphchange.h"

#include "model/document.h"

#include <algorithm>

namespace nereid {

std::optional<GraphChange> composeReplacements(const GraphChange &first, const GraphChange &second)
{
    if (first.balls.size() != second.balls.size())
        return std::nullopt;
    GraphChange result = first;
    for (BallChange &entry : result.balls) {
        if (!entry.isReplacement())
            return std::nullopt;
        const auto it = std::find_if(second.balls.begin(),
                                     second.balls.end(),
                                     [&](const BallChange &b) { return b.id == entry.id; });
        if (it == second.balls.end() || !it->isReplacement())
            return std::nullopt;
        entry.after = it->after;
    }
    return result;
}

bool isNoOpChange(const GraphChange &change)
{
    return std::all_of(change.balls.begin(), change.balls.end(), [](const BallChange &b) {
        return b.isReplacement() && *b.before == *b.after;
    });
}

ApplyGraphChange::ApplyGraphChange(Document *document,
                                   GraphChange change,
                                   const QString &text,
                                   int mergeKey,
                                   bool alreadyApplied,
                                   QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_document(document)
    , m_change(std::move(change))
    , m_mergeKey(mergeKey)
    , m_skipRedo(alreadyApplied)
{}

void ApplyGraphChange::undo()
{
    m_document->applyChange(m_change.inverted());
}

void ApplyGraphChange::redo()
{
    if (m_skipRedo) {
        m_skipRedo = false;
        return;
    }
    m_document->applyChange(m_change);
}

bool ApplyGraphChange::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const ApplyGraphChange *>(other);
    if (m_mergeKey < 0 || next->m_mergeKey != m_mergeKey || next->m_document != m_document)
        return false;
    std::optional<GraphChange> composed = composeReplacements(m_change, next->m_change);
    if (!composed)
        return false;
    m_change = std::move(*composed);
    setObsolete(isNoOpChange(m_change));
    return true;
}

} // namespace nereid
