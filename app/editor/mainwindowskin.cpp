// The skin part of the main window: the display modes (balls, skin, both, wireframe), the live
// skin that follows the pose, and File ▸ Export Skin. Kept apart from mainwindow.cpp so the two
// can change independently.
#include "app/editor/mainwindow.h"

#include "views/viewport.h"

#ifdef NEREID_HAVE_SKIN
#include "views/liveskin.h"
#include "views/skinexporter.h"
#include "views/skinsnapshot.h"
#endif

#include <QAction>
#include <QActionGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

namespace nereid {

namespace {

/// The menu of the menu bar holding the action named \a objectName, or nullptr.
QMenu *menuHolding(QMenuBar *bar, QAction *action)
{
    for (QAction *entry : bar->actions())
        if (entry->menu() && entry->menu()->actions().contains(action))
            return entry->menu();
    return nullptr;
}

} // namespace

void MainWindow::createSkinUi()
{
    struct ModeSpec
    {
        DisplayMode mode;
        const char *name;
        QString text;
        Qt::Key key;
        QString tip;
    };
    const ModeSpec modes[] = {
        {DisplayMode::Balls,
         "actionDisplayBalls",
         tr("&Balls"),
         Qt::Key_1,
         tr("Show the balls and the struts between linked balls")},
        {DisplayMode::Skin,
         "actionDisplaySkin",
         tr("S&kin"),
         Qt::Key_2,
         tr("Show the skin of the current pose (built in the background)")},
        {DisplayMode::Both,
         "actionDisplayBoth",
         tr("Balls &and Skin"),
         Qt::Key_3,
         tr("Show the balls inside a translucent skin")},
        {DisplayMode::Wireframe,
         "actionDisplayWireframe",
         tr("Skin &Wireframe"),
         Qt::Key_4,
         tr("Show the balls under the skin's triangles")},
    };
    QMenu *view = menuHolding(menuBar(), findChild<QAction *>(QStringLiteral("actionFrameAll")));
    QMenu *display = view ? new QMenu(tr("&Display"), view) : menuBar()->addMenu(tr("&Display"));
    display->setToolTipsVisible(true);
    if (view && !view->actions().isEmpty())
        view->insertMenu(view->actions().value(2), display); // after the framing actions
    QToolBar *toolBar = addToolBar(tr("Display"));
    toolBar->setObjectName(QStringLiteral("DisplayToolBar"));
    m_displayModes = new QActionGroup(this);
    m_displayModes->setExclusive(true);
    for (const ModeSpec &spec : modes) {
        QAction *action = addAction(
            display, QString::fromLatin1(spec.name), spec.text, QKeySequence(spec.key), spec.tip);
        action->setCheckable(true);
        action->setData(static_cast<int>(spec.mode));
        action->setChecked(spec.mode == DisplayMode::Balls);
        m_displayModes->addAction(action);
        toolBar->addAction(action);
        connect(
            action, &QAction::triggered, this, [this, mode = spec.mode] { setDisplayMode(mode); });
    }

    display->addSeparator();
    QAction *preserve = addAction(display,
                                  QStringLiteral("actionPreserveVolume"),
                                  tr("&Preserve Skin Volume"),
                                  QKeySequence(Qt::Key_5),
                                  tr("Shrink the skin so it holds the balls' volume (the "
                                     "document's preserve_volume); off: the balls at full size"));
    preserve->setCheckable(true);
    preserve->setChecked(m_document->preserveVolume());
    connect(preserve, &QAction::toggled, m_document, &Document::setPreserveVolume);
    connect(m_document, &Document::preserveVolumeChanged, preserve, [this, preserve](bool on) {
        const QSignalBlocker blocker(preserve);
        preserve->setChecked(on);
        statusBar()->showMessage(on ? tr("The skin keeps the balls' volume")
                                    : tr("The skin wraps the balls at full size"),
                                 4000);
#ifdef NEREID_HAVE_SKIN
        if (m_liveSkin->isEnabled())
            m_skinStatus->setText(tr("Skin: updating…"));
#endif
    });

    QAction *preview = addAction(display,
                                 QStringLiteral("actionSkinPreview"),
                                 tr("&Quick Skin While Editing"),
                                 QKeySequence(),
                                 tr("While you drag or play, show a coarser skin built in about "
                                    "half the time; the full skin follows when the pose rests"));
    preview->setCheckable(true);
    preview->setChecked(
        QSettings().value(QStringLiteral("skin/previewWhileEditing"), true).toBool());

    m_skinStatus = new QLabel(this);
    m_skinStatus->setObjectName(QStringLiteral("SkinStatus"));
    statusBar()->addPermanentWidget(m_skinStatus);

    QAction *quit = findChild<QAction *>(QStringLiteral("actionQuit"));
    QMenu *file = menuHolding(menuBar(), quit);
    auto *exportAction = new QAction(tr("&Export Skin…"), this);
    exportAction->setObjectName(QStringLiteral("actionExportSkin"));
    exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportAction->setToolTip(tr("Write the skin of the current pose as OBJ, PLY, STL or OFF (%1)")
                                 .arg(exportAction->shortcut().toString(QKeySequence::NativeText)));
    exportAction->setStatusTip(exportAction->toolTip());
    if (file) {
        // Before the separator that precedes Quit.
        const QList<QAction *> actions = file->actions();
        const qsizetype at = actions.indexOf(quit);
        file->insertAction(at > 0 ? actions[at - 1] : quit, exportAction);
    }
    QMainWindow::addAction(exportAction);
    connect(exportAction, &QAction::triggered, this, &MainWindow::exportSkinInteractive);

#ifdef NEREID_HAVE_SKIN
    m_liveSkin = new LiveSkin(this);
    m_liveSkin->setDocument(m_document);
    m_liveSkin->setPreviewWhileEditing(preview->isChecked());
    connect(preview, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("skin/previewWhileEditing"), on);
        m_liveSkin->setPreviewWhileEditing(on);
        statusBar()->showMessage(on ? tr("A quick skin follows drags and playback")
                                    : tr("Every skin is built in full"),
                                 4000);
    });
    m_skinExporter = new SkinExporter(this);
    connect(m_liveSkin,
            &LiveSkin::skinReady,
            this,
            [this](std::shared_ptr<const SkinGeometry> geometry, const QString &summary) {
                if (m_viewport)
                    m_viewport->setSkin(std::move(geometry));
                m_skinStatus->setText(summary);
            });
    // (After the live skin's own connection: it has asked for this pose's skin already.) In a
    // burst the status keeps the previews' summaries, which come too often to be replaced.
    connect(m_document, &Document::poseChanged, this, [this] {
        if (m_liveSkin->isEnabled() && !m_liveSkin->isPreviewing())
            m_skinStatus->setText(tr("Skin: updating…"));
    });
#else
    for (QAction *action : m_displayModes->actions())
        action->setEnabled(static_cast<DisplayMode>(action->data().toInt()) == DisplayMode::Balls);
    exportAction->setEnabled(false);
    preserve->setEnabled(false);
    preview->setEnabled(false);
#endif
    if (!m_viewport) {
        for (QAction *action : m_displayModes->actions())
            action->setEnabled(false);
    }
}

DisplayMode MainWindow::displayMode() const
{
    return m_viewport ? m_viewport->displayMode() : DisplayMode::Balls;
}

void MainWindow::setDisplayMode(DisplayMode mode)
{
    if (!m_viewport)
        return;
    m_viewport->setDisplayMode(mode);
    for (QAction *action : m_displayModes->actions())
        if (static_cast<DisplayMode>(action->data().toInt()) == mode)
            action->setChecked(true);
#ifdef NEREID_HAVE_SKIN
    const bool skin = mode != DisplayMode::Balls;
    m_liveSkin->setEnabled(skin);
    if (!skin)
        m_skinStatus->clear();
    else if (!m_liveSkin->isUpToDate())
        m_skinStatus->setText(tr("Skin: updating…"));
#endif
}

void MainWindow::exportSkinInteractive()
{
#ifdef NEREID_HAVE_SKIN
    QString filter;
    QString path = QFileDialog::getSaveFileName(this,
                                                tr("Export Skin"),
                                                m_document->name() + QStringLiteral(".obj"),
                                                SkinExporter::fileFilter(),
                                                &filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty()) {
        // The suffix of the chosen filter, "Stanford PLY (*.ply)" → ".ply".
        const qsizetype star = filter.indexOf(u'*');
        path += star >= 0 ? filter.mid(star + 1).chopped(1) : QStringLiteral(".obj");
    }
    exportSkin(path);
#endif
}

bool MainWindow::exportSkin(const QString &path)
{
#ifdef NEREID_HAVE_SKIN
    if (!SkinExporter::isSupportedPath(path)) {
        ask(QMessageBox::Warning,
            tr("Export Skin"),
            tr("Cannot export to %1: the skin is written as .obj, .ply, .stl or .off.")
                .arg(QFileInfo(path).fileName()),
            QMessageBox::Ok);
        return false;
    }
    SkinOptions options;
    options.preserveVolume = m_document->preserveVolume();
    if (!m_skinExporter->start(
            skinInputFromPose(m_document->graph(), m_document->pose()), options, path))
        return false;
    auto *progress = new QProgressDialog(tr("Building the skin of frame %1 for %2…")
                                             .arg(m_document->frame())
                                             .arg(QFileInfo(path).fileName()),
                                         tr("Cancel"),
                                         0,
                                         0,
                                         this);
    progress->setObjectName(QStringLiteral("SkinExportProgress"));
    progress->setWindowTitle(tr("Export Skin"));
    progress->setWindowModality(Qt::WindowModal);
    progress->setMinimumDuration(0);
    progress->setAttribute(Qt::WA_DeleteOnClose);
    connect(progress, &QProgressDialog::canceled, m_skinExporter, &SkinExporter::cancel);
    connect(
        m_skinExporter,
        &SkinExporter::finished,
        this,
        [this, progress](bool ok, const QString &message) {
            // Closing a progress dialog reports a cancel: stop listening first.
            progress->disconnect(m_skinExporter);
            progress->close();
            statusBar()->showMessage(message, 8000);
            if (!ok && !message.contains(tr("cancelled")))
                ask(QMessageBox::Warning, tr("Export Skin"), message, QMessageBox::Ok);
            emit skinExportFinished(ok, message);
        },
        Qt::SingleShotConnection);
    progress->show();
    return true;
#else
    Q_UNUSED(path);
    return false;
#endif
}

} // namespace nereid
