#include "model/document.h"

#include "model/commands/applygraphchange.h"
#include "model/commands/setpreservevolume.h"
#include "model/documentio.h"

#include <algorithm>

namespace nereid {

Document::Document(QObject *parent)
    : Document(DocumentData(), parent)
{}

Document::Document(DocumentData data, QObject *parent)
    : QObject(parent)
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) {
        emit modifiedChanged(!clean);
    });
    reset(std::move(data));
}

Document::~Document()
{
    // The commands point back at this document; drop them while it is still whole, without
    // telling listeners (they may be half destroyed themselves, e.g. the window that owns us).
    m_undoStack.blockSignals(true);
    m_undoStack.clear();
}

bool Document::load(const QString &path, QString *error)
{
    LoadResult loaded = loadDocument(path);
    if (!loaded.document) {
        if (error)
            *error = loaded.error;
        return false;
    }
    reset(std::move(*loaded.document), path);
    return true;
}

void Document::reset(DocumentData data, const QString &filePath)
{
    const double frame = data.firstFrame;
    const bool preserveChanged = m_meta.preserveVolume != data.preserveVolume;
    m_scene = Scene(std::move(data.graph), frame);
    data.graph = BallGraph();
    m_meta = std::move(data);
    m_undoStack.clear();
    m_undoStack.setClean();
    m_selection.clear();
    const bool pathChanged = m_filePath != filePath;
    m_filePath = filePath;
    emit documentReset();
    emit poseChanged();
    emit frameChanged(this->frame());
    emit selectionChanged();
    if (pathChanged)
        emit filePathChanged(m_filePath);
    if (preserveChanged)
        emit preserveVolumeChanged(m_meta.preserveVolume);
    emit modifiedChanged(false);
}

bool Document::save(QString *error)
{
    if (!hasFile()) {
        if (error)
            *error = tr("the document has no file yet");
        return false;
    }
    return saveAs(m_filePath, error);
}

bool Document::saveAs(const QString &path, QString *error)
{
    if (!saveDocument(toData(), path, error))
        return false;
    if (m_filePath != path) {
        m_filePath = path;
        emit filePathChanged(m_filePath);
    }
    m_undoStack.setClean();
    return true;
}

DocumentData Document::toData() const
{
    DocumentData data = m_meta;
    data.graph = m_scene.graph();
    return data;
}

QByteArray Document::serialize() const
{
    return serializeDocument(toData());
}

void Document::setSelection(std::vector<int> ids)
{
    std::vector<int> unique;
    for (int id : ids)
        if (graph().contains(id) && std::find(unique.begin(), unique.end(), id) == unique.end())
            unique.push_back(id);
    if (unique == m_selection)
        return;
    m_selection = std::move(unique);
    emit selectionChanged();
}

void Document::setFrame(double frame)
{
    if (frame == this->frame())
        return;
    m_scene.setFrame(frame);
    emit frameChanged(frame);
    emit poseChanged();
}

void Document::setAutoKey(bool autoKey)
{
    if (m_autoKey == autoKey)
        return;
    m_autoKey = autoKey;
    emit autoKeyChanged(autoKey);
}

void Document::setPreserveVolume(bool preserveVolume)
{
    if (preserveVolume != m_meta.preserveVolume)
        m_undoStack.push(new SetPreserveVolume(this, preserveVolume));
}

void Document::applyPreserveVolume(bool preserveVolume)
{
    if (preserveVolume == m_meta.preserveVolume)
        return;
    m_meta.preserveVolume = preserveVolume;
    emit preserveVolumeChanged(preserveVolume);
}

std::optional<Refusal> Document::perform(const EditResult &edit, const QString &text, int mergeId)
{
    if (edit.isRefused()) {
        emit editRefused(text, *edit.refusal);
        return edit.refusal;
    }
    if (edit.change.isEmpty())
        return std::nullopt;
    if (std::optional<Refusal> refusal = m_scene.tryApply(edit.change)) {
        emit editRefused(text, *refusal);
        return refusal;
    }
    emit changed(edit.change);
    pruneSelection();
    emit poseChanged();
    m_undoStack.push(new ApplyGraphChange(this, edit.change, text, mergeId, true));
    if (edit.newBallId >= 0)
        setSelection({edit.newBallId});
    return std::nullopt;
}

void Document::applyChange(const GraphChange &change)
{
    m_scene.apply(change);
    emit changed(change);
    pruneSelection();
    emit poseChanged();
}

void Document::pruneSelection()
{
    const auto gone = [this](int id) { return !graph().contains(id); };
    if (std::none_of(m_selection.begin(), m_selection.end(), gone))
        return;
    m_selection.erase(std::remove_if(m_selection.begin(), m_selection.end(), gone),
                      m_selection.end());
    emit selectionChanged();
}

} // namespace nereid
