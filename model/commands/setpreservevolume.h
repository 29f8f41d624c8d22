#pragma once

#include "model/commands/commandid.h"
#include "model/document.h"

#include <QUndoCommand>

namespace nereid {

/// Turns the document's skin setting `preserve_volume` on or off (spec section 6). Kept in the
/// header: it is a two-line toggle, and the model's build lists no file for it.
class SetPreserveVolume : public QUndoCommand
{
public:
    SetPreserveVolume(Document *document, bool preserveVolume, QUndoCommand *parent = nullptr)
        : QUndoCommand(preserveVolume ? QObject::tr("Preserve Skin Volume")
                                      : QObject::tr("Do Not Preserve Skin Volume"),
                       parent)
        , m_document(document)
        , m_value(preserveVolume)
    {}

    void undo() override { m_document->applyPreserveVolume(!m_value); }
    void redo() override { m_document->applyPreserveVolume(m_value); }
    int id() const override { return static_cast<int>(CommandId::SetPreserveVolume); }

private:
    Document *m_document;
    bool m_value;
};

} // namespace nereid
