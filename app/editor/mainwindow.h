#pragma once

#include "model/document.h"
#include "views/viewportrenderer.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QPointer>

#include <functional>

class QActionGroup;
class QLabel;
class QSpinBox;
class QTimer;

namespace nereid {

class HistoryDock;
class LiveSkin;
class SkinExporter;
class OutlinerDock;
class PropertiesDock;
class Viewport;
class TimeAxis;
class TimelineDock;
class CurveEditorDock;
class SwimCycleDialog;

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
    TimelineDock *timelineDock() const { return m_timeline; }
    CurveEditorDock *curveEditorDock() const { return m_curveEditor; }

    /// Opens \a path (asking nothing); on failure shows the loader's message in a dialog (when
    /// \a quiet is false) and the status bar, and keeps the current document.
    bool openFile(const QString &path, bool quiet = false);
    /// When a recovery file from a crashed session exists, offers to open it.
    void offerRecovery();
    /// Where the autosave goes.
    static QString recoveryFilePath();

    /// How the window asks the user something (a message box by default); tests install
    /// their own answers. Returns the button chosen.
    using Prompt = std::function<QMessageBox::StandardButton(QMessageBox::Icon icon,
                                                             const QString &title,
                                                             const QString &text,
                                                             QMessageBox::StandardButtons buttons)>;
    void setPrompt(Prompt prompt);
    /// Autosave period in milliseconds (a minute by default).
    void setAutosaveInterval(int ms);
    int autosaveInterval() const;

    /// Shows balls, skin, both or wireframe (View menu, keys 1–4); the skin modes keep a live
    /// skin of the current pose building in the background.
    DisplayMode displayMode() const;
    void setDisplayMode(DisplayMode mode);
    /// Opens Animation ▸ Swim Cycle for the chain from the current ball (window modal, not
    /// blocking); nullptr when no ball is selected. OK applies the cycle as one undo step.
    SwimCycleDialog *openSwimCycleDialog();

    /// Builds the skin of the current pose in the background and writes it to \a path (.obj,
    /// .ply, .stl, .off) behind a progress dialog; skinExportFinished() reports. False when the
    /// format is unknown, an export is running or there is no skin library.
    bool exportSkin(const QString &path);

signals:
    void skinExportFinished(bool ok, const QString &message);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createDocks();
    /// Timeline, curve editor and the Animation menu (mainwindowanimation.cpp).
    void createAnimationUi();
    /// Display modes, the live skin and Export Skin (mainwindowskin.cpp).
    void createSkinUi();
    void exportSkinInteractive();
    QMessageBox::StandardButton ask(QMessageBox::Icon icon,
                                    const QString &title,
                                    const QString &text,
                                    QMessageBox::StandardButtons buttons);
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
    TimeAxis *m_timeAxis = nullptr;
    TimelineDock *m_timeline = nullptr;
    CurveEditorDock *m_curveEditor = nullptr;
    QMenu *m_recentMenu = nullptr;
    QSpinBox *m_frameBox = nullptr;
    QTimer *m_autosaveTimer;
    Prompt m_prompt;
    LiveSkin *m_liveSkin = nullptr;
    SkinExporter *m_skinExporter = nullptr;
    QActionGroup *m_displayModes = nullptr;
    QLabel *m_skinStatus = nullptr;
    QPointer<SwimCycleDialog> m_swimDialog;
    bool m_recovered = false; ///< the document came from a recovery file and is not saved yet
};

} // namespace nereid
