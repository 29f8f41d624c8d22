#pragma once

#include "model/document.h"

#include <QMainWindow>

class QLabel;
class QSpinBox;
class QTimer;

namespace nereid {

class HistoryDock;
class OutlinerDock;
class PropertiesDock;
class Viewport;

/// The editor's window: the viewport in the middle, outliner, properties and history docks,
/// menus with every action (the paper's keys for the edits), file handling with recent files,
/// "save changes?" prompts, autosave to a recovery file, and a status bar saying what happened.
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    Document *document() const { return m_document; }
    /// The viewport, or nullptr when OpenGL is not available.
    Viewport *viewport() const { return m_viewport; }

    /// Opens \a path (asking nothing); on failure shows the loader's message in a dialog (when
    /// \a quiet is false) and the status bar, and keeps the current document.
    bool openFile(const QString &path, bool quiet = false);
    /// When a recovery file from a crashed session exists, offers to open it.
    void offerRecovery();
    /// Where the autosave goes.
    static QString recoveryFilePath();

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createDocks();
    QAction *addAction(QMenu *menu,
                       const QString &objectName,
                       const QString &text,
                       const QKeySequence &shortcut,
                       const QString &toolTip);
    void runEdit(EditOperation operation);
    void newDocument();
    void open();
    bool save();
    bool saveAs();
    /// Asks whether to save a modified document; false when the user cancels.
    bool maybeSave();
    bool isModified() const;
    void autosave();
    void removeRecoveryFile();
    void addRecentFile(const QString &path);
    void updateRecentFilesMenu();
    void updateTitle();
    void showRefusal(const QString &text, const Refusal &refusal);

    Document *m_document;
    Viewport *m_viewport = nullptr;
    OutlinerDock *m_outliner;
    PropertiesDock *m_properties;
    HistoryDock *m_history;
    QMenu *m_recentMenu = nullptr;
    QSpinBox *m_frameBox = nullptr;
    QTimer *m_autosaveTimer;
    bool m_recovered = false; ///< the document came from a recovery file and is not saved yet
};

} // namespace nereid
