#pragma once

#include "model/documentdata.h"
#include "model/edits.h"
#include "model/scene.h"

#include <QObject>
#include <QUndoStack>

#include <optional>
#include <vector>

namespace nereid {

/// An open document: the file's data, the graph posed at the current frame (a Scene), one undo
/// stack, the selection and the file path. Every lasting change goes through perform() (or an
/// undo command calling applyChange()); views listen to the signals.
class Document : public QObject
{
    Q_OBJECT

public:
    explicit Document(QObject *parent = nullptr);
    explicit Document(DocumentData data, QObject *parent = nullptr);
    ~Document() override;

    /// Loads \a path (a file or a resource). On failure nothing changes and \a error says why.
    bool load(const QString &path, QString *error);
    /// Replaces the whole content (clears the undo stack and the selection).
    void reset(DocumentData data, const QString &filePath = QString());
    /// Saves to filePath() / to \a path (which becomes the file path); marks the stack clean.
    bool save(QString *error);
    bool saveAs(const QString &path, QString *error);

    /// The document as plain data (a copy of the graph), and its file text.
    DocumentData toData() const;
    QByteArray serialize() const;

    const Scene &scene() const { return m_scene; }
    const BallGraph &graph() const { return m_scene.graph(); }
    const Pose &pose() const { return m_scene.pose(); }
    QUndoStack *undoStack() { return &m_undoStack; }

    QString name() const { return m_meta.name; }
    double fps() const { return m_meta.fps; }
    double firstFrame() const { return m_meta.firstFrame; }
    double lastFrame() const { return m_meta.lastFrame; }

    /// The skin's `preserve_volume` setting: the skin's alpha is searched so its volume matches
    /// the balls'. setPreserveVolume() pushes an undo command; applyPreserveVolume() is what the
    /// command calls.
    bool preserveVolume() const { return m_meta.preserveVolume; }
    void setPreserveVolume(bool preserveVolume);
    void applyPreserveVolume(bool preserveVolume);

    /// The file this document was loaded from or saved to; empty for a new one. A resource path
    /// (":/...") counts as no file for saving.
    QString filePath() const { return m_filePath; }
    bool hasFile() const { return !m_filePath.isEmpty() && !m_filePath.startsWith(u':'); }
    bool isModified() const { return !m_undoStack.isClean(); }

    /// Selected ball ids; the first is the current ball (-1 when none).
    const std::vector<int> &selection() const { return m_selection; }
    void setSelection(std::vector<int> ids);
    int currentBall() const { return m_selection.empty() ? -1 : m_selection.front(); }

    double frame() const { return m_scene.frame(); }
    void setFrame(double frame);

    /// Pose edits key the changed DOFs at the current frame when on.
    bool isAutoKey() const { return m_autoKey; }
    void setAutoKey(bool autoKey);

    /// Checks \a edit with the scene and, when accepted, pushes one undo command named \a text
    /// (merged with the previous one when both carry the same \a mergeId >= 0 and change the
    /// same balls). Returns the refusal otherwise (also emitted as editRefused()). A no-op edit
    /// pushes nothing. The ball an add/insert created becomes the selection.
    std::optional<Refusal> perform(const EditResult &edit, const QString &text, int mergeId = -1);

    /// Applies a change known to be valid (used by the undo commands), then notifies.
    void applyChange(const GraphChange &change);

signals:
    /// The graph changed by \a change (as applied: for an undo, the inverted change).
    void changed(const nereid::GraphChange &change);
    /// Some ball's world placement may have changed (after changed(), setFrame(), reset()).
    void poseChanged();
    /// The whole content was replaced (load, new).
    void documentReset();
    void selectionChanged();
    void frameChanged(double frame);
    void autoKeyChanged(bool autoKey);
    /// The skin's preserve_volume setting changed (a command, its undo, or reset()).
    void preserveVolumeChanged(bool preserveVolume);
    void filePathChanged(const QString &filePath);
    void modifiedChanged(bool modified);
    /// An edit named \a text was refused for \a refusal.
    void editRefused(const QString &text, const nereid::Refusal &refusal);

private:
    void pruneSelection();

    DocumentData m_meta; ///< everything but the graph, which lives in m_scene
    Scene m_scene;
    QUndoStack m_undoStack;
    std::vector<int> m_selection;
    QString m_filePath;
    bool m_autoKey = false;
};

} // namespace nereid
