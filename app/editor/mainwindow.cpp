#include "app/editor/mainwindow.h"

#include "model/documentio.h"
#include "views/historydock.h"
#include "views/outlinerdock.h"
#include "views/propertiesdock.h"
#include "views/viewport.h"

#include <QAction>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDir>
#include <QDirIterator>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

namespace nereid {

namespace {

constexpr int kMaxRecentFiles = 8;
constexpr int kAutosaveMs = 60 * 1000;

QString fileFilter()
{
    return MainWindow::tr("Nereid creatures (*.nereid);;All files (*)");
}

QString describeCollisions(const Refusal &refusal)
{
    QStringList pairs;
    for (const auto &[a, b] : refusal.collisions)
        pairs << MainWindow::tr("%1 and %2").arg(a).arg(b);
    if (pairs.isEmpty())
        return QString();
    return MainWindow::tr(" (balls %1 would collide)").arg(pairs.join(u", "));
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_document(new Document(this))
    , m_autosaveTimer(new QTimer(this))
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    if (Viewport::isOpenGLAvailable()) {
        m_viewport = new Viewport(this);
        m_viewport->setObjectName(QStringLiteral("Viewport"));
        m_viewport->setDocument(m_document);
        setCentralWidget(m_viewport);
    } else {
        auto *message = new QLabel(
            tr("OpenGL 3.3 is not available on this system, so the 3D view cannot be shown.\n"
               "The outliner, properties and history still work."),
            this);
        message->setAlignment(Qt::AlignCenter);
        message->setWordWrap(true);
        setCentralWidget(message);
    }
    createDocks();
    createActions();
    createAnimationUi();
    createSkinUi();

    connect(m_document, &Document::editRefused, this, &MainWindow::showRefusal);
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::documentReset, this, &MainWindow::updateTitle);
    connect(m_document, &Document::frameChanged, this, [this](double frame) {
        const QSignalBlocker blocker(m_frameBox);
        m_frameBox->setValue(qRound(frame));
    });
    connect(m_document->undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (m_document->undoStack()->count() == 0)
            return;
        const QUndoCommand *command
            = m_document->undoStack()->command(m_document->undoStack()->index() - 1);
        if (command)
            statusBar()->showMessage(tr("%1 done").arg(command->text()), 4000);
    });
    connect(m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer->start(kAutosaveMs);

    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1400, 900);
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    updateRecentFilesMenu();
    updateTitle();
    statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() = default;

QAction *MainWindow::addAction(QMenu *menu,
                               const QString &objectName,
                               const QString &text,
                               const QKeySequence &shortcut,
                               const QString &toolTip)
{
    auto *action = new QAction(text, this);
    action->setObjectName(objectName);
    if (!shortcut.isEmpty())
        action->setShortcut(shortcut);
    action->setToolTip(
        shortcut.isEmpty()
            ? toolTip
            : tr("%1 (%2)").arg(toolTip, shortcut.toString(QKeySequence::NativeText)));
    action->setStatusTip(toolTip);
    menu->addAction(action);
    QMainWindow::addAction(action); // shortcuts work whatever has the focus
    return action;
}

void MainWindow::createActions()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->setToolTipsVisible(true);
    connect(addAction(file,
                      QStringLiteral("actionNew"),
                      tr("&New"),
                      QKeySequence::New,
                      tr("Start a new creature from one ball")),
            &QAction::triggered,
            this,
            &MainWindow::newDocument);
    connect(addAction(file,
                      QStringLiteral("actionOpen"),
                      tr("&Open…"),
                      QKeySequence::Open,
                      tr("Open a .nereid file")),
            &QAction::triggered,
            this,
            &MainWindow::open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recentMenu->setToolTipsVisible(true);
    // The built-in creatures (resources/creatures), opened as Open does.
    QMenu *examples = file->addMenu(tr("&Examples"));
    examples->setObjectName(QStringLiteral("menuExamples"));
    QStringList examplePaths;
    for (QDirIterator it(QStringLiteral(":/creatures"), {QStringLiteral("*.nereid")}, QDir::Files);
         it.hasNext();)
        examplePaths << it.next();
    examplePaths.sort();
    for (const QString &path : std::as_const(examplePaths)) {
        QString name = QFileInfo(path).completeBaseName();
        name[0] = name[0].toUpper();
        QAction *action = examples->addAction(name);
        action->setObjectName(QStringLiteral("actionExample") + name);
        connect(action, &QAction::triggered, this, [this, path] {
            if (maybeSave() && openFile(path))
                removeRecoveryFile();
        });
    }
    examples->setEnabled(!examplePaths.isEmpty());
    connect(addAction(file,
                      QStringLiteral("actionSave"),
                      tr("&Save"),
                      QKeySequence::Save,
                      tr("Save the creature")),
            &QAction::triggered,
            this,
            &MainWindow::save);
    connect(addAction(file,
                      QStringLiteral("actionSaveAs"),
                      tr("Save &As…"),
                      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S),
                      tr("Save the creature to another file")),
            &QAction::triggered,
            this,
            &MainWindow::saveAs);
    file->addSeparator();
    connect(addAction(file,
                      QStringLiteral("actionQuit"),
                      tr("&Quit"),
                      QKeySequence::Quit,
                      tr("Close the editor")),
            &QAction::triggered,
            this,
            &QWidget::close);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->setToolTipsVisible(true);
    QUndoStack *stack = m_document->undoStack();
    QAction *undo = addAction(edit,
                              QStringLiteral("actionUndo"),
                              tr("&Undo"),
                              QKeySequence::Undo,
                              tr("Undo the last edit"));
    connect(undo, &QAction::triggered, stack, &QUndoStack::undo);
    connect(stack, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
    undo->setEnabled(false);
    QAction *redo = addAction(edit,
                              QStringLiteral("actionRedo"),
                              tr("&Redo"),
                              QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z),
                              tr("Redo the edit undone last"));
    redo->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    connect(redo, &QAction::triggered, stack, &QUndoStack::redo);
    connect(stack, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
    redo->setEnabled(false);
    edit->addSeparator();

    struct EditSpec
    {
        EditOperation operation;
        const char *name;
        QString text;
        QKeySequence key;
        QString tip;
    };
    const EditSpec edits[] = {
        {EditOperation::Add,
         "actionAdd",
         tr("&Add Ball"),
         QKeySequence(Qt::Key_A),
         tr("Add a child ball to the selected ball")},
        {EditOperation::Insert,
         "actionInsert",
         tr("&Insert Ball"),
         QKeySequence(Qt::Key_I),
         tr("Insert a ball between the selected ball and its first child")},
        {EditOperation::Delete,
         "actionDelete",
         tr("&Delete Ball"),
         QKeySequence(Qt::Key_D),
         tr("Delete the selected ball")},
        {EditOperation::Triplet,
         "actionTriplet",
         tr("Make &Triplet"),
         QKeySequence(Qt::Key_T),
         tr("Make the selected ball touch its parent and grandparent")},
        {EditOperation::Quadruplet,
         "actionQuadruplet",
         tr("Make &Quadruplet"),
         QKeySequence(Qt::Key_Q),
         tr("Make the selected ball touch three of its ancestors")},
        {EditOperation::Smooth,
         "actionSmooth",
         tr("&Smooth"),
         QKeySequence(Qt::Key_BracketLeft),
         tr("Straighten the angles below the selected ball (everything when none)")},
        {EditOperation::Unsmooth,
         "actionUnsmooth",
         tr("&Unsmooth"),
         QKeySequence(Qt::Key_BracketRight),
         tr("Bend the angles below the selected ball (everything when none)")},
    };
    for (const EditSpec &spec : edits) {
        QAction *action
            = addAction(edit, QString::fromLatin1(spec.name), spec.text, spec.key, spec.tip);
        if (spec.operation == EditOperation::Delete)
            action->setShortcuts({spec.key, QKeySequence(QKeySequence::Delete)});
        connect(action, &QAction::triggered, this, [this, operation = spec.operation] {
            runEdit(operation);
        });
    }
    edit->addSeparator();
    QAction *autoKey = addAction(edit,
                                 QStringLiteral("actionAutoKey"),
                                 tr("Auto &Key"),
                                 QKeySequence(Qt::Key_K),
                                 tr("Pose edits key the changed values at the current frame"));
    autoKey->setCheckable(true);
    connect(autoKey, &QAction::toggled, m_document, &Document::setAutoKey);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->setToolTipsVisible(true);
    connect(addAction(view,
                      QStringLiteral("actionFrameSelection"),
                      tr("&Frame Selection"),
                      QKeySequence(Qt::Key_F),
                      tr("Fit the selected balls into the view")),
            &QAction::triggered,
            this,
            [this] {
                if (m_viewport)
                    m_viewport->frameSelection();
            });
    connect(addAction(view,
                      QStringLiteral("actionFrameAll"),
                      tr("Frame &All"),
                      QKeySequence(Qt::Key_Home),
                      tr("Fit the whole creature into the view")),
            &QAction::triggered,
            this,
            [this] {
                if (m_viewport)
                    m_viewport->frameAll();
            });
    view->addSeparator();
    for (QDockWidget *dock : {static_cast<QDockWidget *>(m_outliner),
                              static_cast<QDockWidget *>(m_properties),
                              static_cast<QDockWidget *>(m_history)})
        view->addAction(dock->toggleViewAction());

    QToolBar *timeBar = addToolBar(tr("Time"));
    timeBar->setObjectName(QStringLiteral("TimeToolBar"));
    timeBar->addWidget(new QLabel(tr(" Frame ")));
    m_frameBox = new QSpinBox;
    m_frameBox->setRange(-100000, 100000);
    m_frameBox->setToolTip(tr("The current frame: edits and the view act at this frame"));
    timeBar->addWidget(m_frameBox);
    connect(m_frameBox, &QSpinBox::valueChanged, m_document, [this](int frame) {
        m_document->setFrame(frame);
    });
    timeBar->addAction(autoKey);
}

void MainWindow::createDocks()
{
    m_outliner = new OutlinerDock(this);
    m_properties = new PropertiesDock(this);
    m_history = new HistoryDock(this);
    m_outliner->setDocument(m_document);
    m_properties->setDocument(m_document);
    m_history->setDocument(m_document);
    addDockWidget(Qt::LeftDockWidgetArea, m_outliner);
    addDockWidget(Qt::RightDockWidgetArea, m_properties);
    addDockWidget(Qt::RightDockWidgetArea, m_history);
}

void MainWindow::runEdit(EditOperation operation)
{
    const int selected = m_document->currentBall();
    std::optional<int> ball;
    if (selected >= 0)
        ball = selected;
    const bool wholeModel
        = operation == EditOperation::Smooth || operation == EditOperation::Unsmooth;
    if (!ball && !wholeModel) {
        statusBar()->showMessage(tr("Select a ball first"), 4000);
        return;
    }
    const QString name = editOperationName(operation);
    const QString text = name.left(1).toUpper() + name.mid(1);
    m_document->perform(nereid::runEdit(m_document->scene(), operation, ball), text);
}

void MainWindow::showRefusal(const QString &text, const Refusal &refusal)
{
    // Some reasons name the pair already ("at frame 7 balls 3 and 9 would collide").
    const QString pairs = refusal.reason.contains(QLatin1String("collide"))
                              ? QString()
                              : describeCollisions(refusal);
    statusBar()->showMessage(tr("%1 refused: %2%3").arg(text, refusal.reason, pairs), 8000);
}

bool MainWindow::openFile(const QString &path, bool quiet)
{
    QString error;
    if (!m_document->load(path, &error)) {
        const QString message
            = tr("Could not open %1:\n%2").arg(QDir::toNativeSeparators(path), error);
        statusBar()->showMessage(message.simplified(), 8000);
        if (!quiet)
            ask(QMessageBox::Warning, tr("Open"), message, QMessageBox::Ok);
        return false;
    }
    m_recovered = false;
    if (m_document->hasFile())
        addRecentFile(path);
    statusBar()->showMessage(
        tr("Opened %1 (%2 balls)").arg(QFileInfo(path).fileName()).arg(m_document->graph().size()),
        4000);
    return true;
}

void MainWindow::newDocument()
{
    if (!maybeSave())
        return;
    DocumentData data;
    data.name = tr("untitled");
    Ball root;
    root.id = 0;
    root.name = tr("root");
    data.graph = BallGraph({root});
    m_document->reset(std::move(data));
    m_recovered = false;
    removeRecoveryFile();
    statusBar()->showMessage(tr("New creature"), 4000);
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), QString(), fileFilter());
    if (!path.isEmpty() && openFile(path))
        removeRecoveryFile();
}

bool MainWindow::save()
{
    if (!m_document->hasFile())
        return saveAs();
    QString error;
    if (!m_document->save(&error)) {
        ask(QMessageBox::Warning,
            tr("Save"),
            tr("Could not save:\n%1").arg(error),
            QMessageBox::Ok);
        return false;
    }
    m_recovered = false;
    removeRecoveryFile();
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(m_document->filePath()).fileName()),
                             4000);
    return true;
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save As"), m_document->name() + QStringLiteral(".nereid"), fileFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".nereid");
    QString error;
    if (!m_document->saveAs(path, &error)) {
        ask(QMessageBox::Warning,
            tr("Save As"),
            tr("Could not save:\n%1").arg(error),
            QMessageBox::Ok);
        return false;
    }
    m_recovered = false;
    removeRecoveryFile();
    addRecentFile(path);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

bool MainWindow::isModified() const
{
    return m_document->isModified() || m_recovered;
}

bool MainWindow::maybeSave()
{
    if (!isModified())
        return true;
    const auto answer
        = ask(QMessageBox::Question,
              tr("Save changes?"),
              tr("The creature \"%1\" has unsaved changes. Save them?").arg(m_document->name()),
              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::setPrompt(Prompt prompt)
{
    m_prompt = std::move(prompt);
}

QMessageBox::StandardButton MainWindow::ask(QMessageBox::Icon icon,
                                            const QString &title,
                                            const QString &text,
                                            QMessageBox::StandardButtons buttons)
{
    if (m_prompt)
        return m_prompt(icon, title, text, buttons);
    QMessageBox box(icon, title, text, buttons, this);
    // The first button offered is the default: Save, Yes or Ok.
    for (QMessageBox::StandardButton button :
         {QMessageBox::Save, QMessageBox::Yes, QMessageBox::Ok})
        if (buttons & button) {
            box.setDefaultButton(button);
            break;
        }
    return static_cast<QMessageBox::StandardButton>(box.exec());
}

void MainWindow::setAutosaveInterval(int ms)
{
    m_autosaveTimer->start(ms);
}

int MainWindow::autosaveInterval() const
{
    return m_autosaveTimer->interval();
}

QString MainWindow::recoveryFilePath()
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).filePath(QStringLiteral("recovery.nereid"));
}

void MainWindow::autosave()
{
    if (!isModified())
        return;
    QDir().mkpath(QFileInfo(recoveryFilePath()).absolutePath());
    QString error;
    if (saveDocument(m_document->toData(), recoveryFilePath(), &error)) {
        QSettings().setValue(QStringLiteral("recovery/original"), m_document->filePath());
        statusBar()->showMessage(tr("Autosaved for recovery"), 2000);
    } else {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 8000);
    }
}

void MainWindow::removeRecoveryFile()
{
    QFile::remove(recoveryFilePath());
    QSettings().remove(QStringLiteral("recovery"));
}

void MainWindow::offerRecovery()
{
    if (!QFile::exists(recoveryFilePath()))
        return;
    const QString original = QSettings().value(QStringLiteral("recovery/original")).toString();
    const auto answer
        = ask(QMessageBox::Question,
              tr("Recover unsaved changes?"),
              tr("Nereid did not close cleanly last time. Recover the unsaved changes%1?")
                  .arg(original.isEmpty() ? QString() : tr(" to %1").arg(original)),
              QMessageBox::Yes | QMessageBox::No);
    if (answer != QMessageBox::Yes) {
        removeRecoveryFile();
        return;
    }
    LoadResult loaded = loadDocument(recoveryFilePath());
    if (!loaded.document) {
        ask(QMessageBox::Warning,
            tr("Recover"),
            tr("The recovery file could not be read:\n%1").arg(loaded.error),
            QMessageBox::Ok);
        return;
    }
    m_document->reset(std::move(*loaded.document), original);
    m_recovered = true;
    updateTitle();
    statusBar()->showMessage(tr("Recovered unsaved changes; save them to keep them"), 8000);
}

void MainWindow::addRecentFile(const QString &path)
{
    QSettings settings;
    QStringList files = settings.value(QStringLiteral("recentFiles")).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), files);
    updateRecentFilesMenu();
}

void MainWindow::updateRecentFilesMenu()
{
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    const QStringList files = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString &path : files) {
        QAction *action = m_recentMenu->addAction(QFileInfo(path).fileName());
        action->setToolTip(QDir::toNativeSeparators(path));
        connect(action, &QAction::triggered, this, [this, path] {
            if (maybeSave() && openFile(path))
                removeRecoveryFile();
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::updateTitle()
{
    const QString name
        = m_document->hasFile() ? QFileInfo(m_document->filePath()).fileName() : m_document->name();
    setWindowTitle(tr("%1[*] — Nereid").arg(name.isEmpty() ? tr("untitled") : name));
    setWindowModified(isModified());
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    removeRecoveryFile();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls() && event->mimeData()->urls().front().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QString path = event->mimeData()->urls().front().toLocalFile();
    event->acceptProposedAction();
    if (maybeSave() && openFile(path))
        removeRecoveryFile();
}

} // namespace nereid
