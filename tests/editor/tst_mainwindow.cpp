// The main window's file handling and views, driven as a user would (needs a display: xvfb):
// autosave and recovery, drag and drop, "save changes?", load errors, every DOF spin box of the
// properties dock, the display modes with the live skin, and the skin export.
#include "app/editor/mainwindow.h"
#include "model/documentio.h"
#include "tests/support/editorwindow.h"
#include "views/liveskin.h"
#include "views/propertiesdock.h"
#include "views/viewport.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <Eigen/Geometry>

using namespace nereid;

namespace {

/// One question the window asked, and the answer the test gave.
struct Asked
{
    QMessageBox::Icon icon;
    QString title;
    QString text;
};

const QString kOctopus = QStringLiteral(":/creatures/octopus.nereid");
const QString kSpecExample = QStringLiteral(NEREID_TEST_DATA "/spec-example.nereid");

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void autosaveWritesRecoveryWhileModified();
    void nextStartOffersRecovery();
    void declinedRecoveryIsRemoved();
    void dropOpensFile();
    void dropAsksToSaveFirst();
    void saveChangesPrompt_data();
    void saveChangesPrompt();
    void unmodifiedAsksNothing();
    void loadErrorQuotesMessageAndKeepsDocument();
    void everyDofSpinBoxPushesCommand_data();
    void everyDofSpinBoxPushesCommand();
    void viewportRedrawsOnlyOnChange();
    void displayModeToggle();
    void skinFollowsPoseWithoutBlocking();
    void exportSkin_data();
    void exportSkin();
    void exportSkinRefusesUnknownFormat();

private:
    /// A fresh, shown window whose questions are answered from m_answers (Cancel when empty).
    std::unique_ptr<MainWindow> makeWindow();
    /// Makes one undoable change (grows the mantle tip a little).
    void modify(MainWindow &window);
    QString copyOfOctopus(const QString &name) const;

    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<QTemporaryDir> m_dir;
    QList<QMessageBox::StandardButton> m_answers;
    QList<Asked> m_asked;
};

void TestMainWindow::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_mainwindow"));
}

void TestMainWindow::init()
{
    QFile::remove(MainWindow::recoveryFilePath());
    QSettings().clear();
    m_dir = std::make_unique<QTemporaryDir>();
    QVERIFY(m_dir->isValid());
    m_answers.clear();
    m_asked.clear();
    m_window = makeWindow();
    QVERIFY(m_window->openFile(kOctopus, true));
}

void TestMainWindow::cleanup()
{
    if (m_window) {
        m_window->document()->undoStack()->setClean();
        m_window.reset();
    }
    QFile::remove(MainWindow::recoveryFilePath());
}

std::unique_ptr<MainWindow> TestMainWindow::makeWindow()
{
    auto window = std::make_unique<MainWindow>();
    window->setPrompt([this](QMessageBox::Icon icon,
                             const QString &title,
                             const QString &text,
                             QMessageBox::StandardButtons) {
        m_asked.append({icon, title, text});
        return m_answers.isEmpty() ? QMessageBox::Cancel : m_answers.takeFirst();
    });
    window->resize(1200, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        qWarning("window not exposed");
    return window;
}

void TestMainWindow::modify(MainWindow &window)
{
    Document *document = window.document();
    const double radius = document->graph().find(2)->radius.evaluate(0);
    QVERIFY(!document->perform(setDof(document->scene(), 2, Dof::Radius, radius * 0.97, false),
                               QStringLiteral("Set radius")));
    QVERIFY(document->isModified());
}

QString TestMainWindow::copyOfOctopus(const QString &name) const
{
    const QString path = m_dir->filePath(name);
    QFile::remove(path);
    if (!QFile::copy(kOctopus, path))
        return QString();
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    return path;
}

void TestMainWindow::autosaveWritesRecoveryWhileModified()
{
    const QString recovery = MainWindow::recoveryFilePath();
    m_window->setAutosaveInterval(30);
    QCOMPARE(m_window->autosaveInterval(), 30);
    // Unmodified: nothing is written.
    QTest::qWait(150);
    QVERIFY(!QFile::exists(recovery));
    modify(*m_window);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(recovery), 3000);
    const LoadResult saved = loadDocument(recovery);
    QVERIFY2(saved.document, qPrintable(saved.error));
    QCOMPARE(saved.document->graph.find(2)->radius.evaluate(0),
             m_window->document()->graph().find(2)->radius.evaluate(0));
    // Saving (here: closing after discarding) removes it.
    m_answers = {QMessageBox::Discard};
    QVERIFY(m_window->close());
    QVERIFY(!QFile::exists(recovery));
}

void TestMainWindow::nextStartOffersRecovery()
{
    m_window->setAutosaveInterval(30);
    modify(*m_window);
    const double radius = m_window->document()->graph().find(2)->radius.evaluate(0);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(MainWindow::recoveryFilePath()), 3000);
    // A crash: the window goes away without closing.
    m_window->setAutosaveInterval(1000000);
    m_window->document()->undoStack()->setClean();
    m_window.reset();
    QVERIFY(QFile::exists(MainWindow::recoveryFilePath()));

    m_window = makeWindow();
    QVERIFY(m_window->openFile(kOctopus, true));
    m_answers = {QMessageBox::Yes};
    m_window->offerRecovery();
    QCOMPARE(m_asked.size(), 1);
    QCOMPARE(m_asked[0].title, QStringLiteral("Recover unsaved changes?"));
    QCOMPARE(m_window->document()->graph().find(2)->radius.evaluate(0), radius);
    // The recovered changes are not saved yet: the window says so, and closing asks.
    QVERIFY(m_window->isWindowModified());
    m_answers = {QMessageBox::Cancel};
    QVERIFY(!m_window->close());
    QCOMPARE(m_asked.last().title, QStringLiteral("Save changes?"));
    m_answers = {QMessageBox::Discard};
    QVERIFY(m_window->close());
}

void TestMainWindow::declinedRecoveryIsRemoved()
{
    m_window->setAutosaveInterval(30);
    modify(*m_window);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(MainWindow::recoveryFilePath()), 3000);
    m_window->document()->undoStack()->setClean();
    m_window.reset();
    m_window = makeWindow();
    QVERIFY(m_window->openFile(kOctopus, true));
    const QByteArray before = m_window->document()->serialize();
    m_answers = {QMessageBox::No};
    m_window->offerRecovery();
    QCOMPARE(m_asked.size(), 1);
    QVERIFY(!QFile::exists(MainWindow::recoveryFilePath()));
    QCOMPARE(m_window->document()->serialize(), before);
    // Nothing left to offer next time.
    m_window->offerRecovery();
    QCOMPARE(m_asked.size(), 1);
}

static bool sendDrop(QWidget *target, const QList<QUrl> &urls)
{
    QMimeData mime;
    mime.setUrls(urls);
    const QPointF at(target->width() / 2.0, target->height() / 2.0);
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(target, &enter);
    if (!enter.isAccepted())
        return false;
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(target, &drop);
    return true;
}

void TestMainWindow::dropOpensFile()
{
    const QString path = copyOfOctopus(QStringLiteral("dropped.nereid"));
    QVERIFY(!path.isEmpty());
    QVERIFY(sendDrop(m_window.get(), {QUrl::fromLocalFile(path)}));
    QCOMPARE(m_window->document()->filePath(), path);
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("dropped.nereid")));
    QVERIFY(m_asked.isEmpty());
    // A remote URL is not taken.
    QVERIFY(!sendDrop(m_window.get(), {QUrl(QStringLiteral("https://example.org/x.nereid"))}));
}

void TestMainWindow::dropAsksToSaveFirst()
{
    const QString path = copyOfOctopus(QStringLiteral("dropped.nereid"));
    modify(*m_window);
    const QByteArray before = m_window->document()->serialize();
    m_answers = {QMessageBox::Cancel};
    QVERIFY(sendDrop(m_window.get(), {QUrl::fromLocalFile(path)}));
    QCOMPARE(m_asked.size(), 1);
    QCOMPARE(m_asked[0].title, QStringLiteral("Save changes?"));
    QCOMPARE(m_window->document()->serialize(), before);
    QVERIFY(m_window->document()->filePath() != path);
    m_answers = {QMessageBox::Discard};
    QVERIFY(sendDrop(m_window.get(), {QUrl::fromLocalFile(path)}));
    QCOMPARE(m_window->document()->filePath(), path);
}

void TestMainWindow::saveChangesPrompt_data()
{
    QTest::addColumn<QString>("trigger");
    QTest::addColumn<int>("answer");
    QTest::addColumn<bool>("proceeds");
    QTest::addColumn<bool>("saved");
    for (const QString &trigger : {QStringLiteral("close"), QStringLiteral("new")}) {
        QTest::addRow("%s cancel", qPrintable(trigger))
            << trigger << int(QMessageBox::Cancel) << false << false;
        QTest::addRow("%s discard", qPrintable(trigger))
            << trigger << int(QMessageBox::Discard) << true << false;
        QTest::addRow("%s save", qPrintable(trigger))
            << trigger << int(QMessageBox::Save) << true << true;
    }
    // Open asks before its file dialog; a cancel never shows that dialog.
    QTest::addRow("open cancel") << QStringLiteral("open") << int(QMessageBox::Cancel) << false
                                 << false;
}

void TestMainWindow::saveChangesPrompt()
{
    QFETCH(QString, trigger);
    QFETCH(int, answer);
    QFETCH(bool, proceeds);
    QFETCH(bool, saved);
    const QString path = copyOfOctopus(QStringLiteral("creature.nereid"));
    QVERIFY(m_window->openFile(path, true));
    const QByteArray original = m_window->document()->serialize();
    modify(*m_window);
    const QByteArray modified = m_window->document()->serialize();
    m_answers = {QMessageBox::StandardButton(answer)};
    if (trigger == u"close") {
        QCOMPARE(m_window->close(), proceeds);
        QCOMPARE(m_window->isVisible(), !proceeds);
    } else {
        const QString name
            = trigger == u"new" ? QStringLiteral("actionNew") : QStringLiteral("actionOpen");
        QAction *action = m_window->findChild<QAction *>(name);
        QVERIFY(action);
        action->trigger();
        if (trigger == u"new")
            QCOMPARE(m_window->document()->graph().size() == 1, proceeds);
    }
    QCOMPARE(m_asked.size(), 1);
    QCOMPARE(m_asked[0].icon, QMessageBox::Question);
    QCOMPARE(m_asked[0].title, QStringLiteral("Save changes?"));
    QVERIFY(m_asked[0].text.contains(QStringLiteral("octopus")));
    if (!proceeds)
        QCOMPARE(m_window->document()->serialize(), modified);
    // The file on disk holds the change only when the answer was Save.
    const LoadResult onDisk = loadDocument(path);
    QVERIFY(onDisk.document);
    QCOMPARE(serializeDocument(*onDisk.document) == original, !saved);
}

void TestMainWindow::unmodifiedAsksNothing()
{
    m_window->findChild<QAction *>(QStringLiteral("actionNew"))->trigger();
    QCOMPARE(m_window->document()->graph().size(), 1);
    QVERIFY(m_window->close());
    QVERIFY(m_asked.isEmpty());
}

void TestMainWindow::loadErrorQuotesMessageAndKeepsDocument()
{
    const QString path = m_dir->filePath(QStringLiteral("broken.nereid"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"format": "nereid", "version": 1, "name": "broken", "fps": 24,
 "frames": [0, 48],
 "balls": [{"id": 0, "radius": 1},
           {"id": 1, "parents": [0], "radius": 0.5},
           {"id": 2, "parents": [1], "radius": 0.5},
           {"id": 3, "parents": [42], "radius": 0.5}]})");
    file.close();
    modify(*m_window);
    const QByteArray before = m_window->document()->serialize();
    const QString filePath = m_window->document()->filePath();
    const int commands = m_window->document()->undoStack()->count();

    QVERIFY(!m_window->openFile(path));
    QCOMPARE(m_asked.size(), 1);
    QCOMPARE(m_asked[0].icon, QMessageBox::Warning);
    // The loader's own sentence, naming the place in the spec's style.
    QVERIFY2(m_asked[0].text.contains(QStringLiteral("balls[3].parents[0]: no ball has id 42")),
             qPrintable(m_asked[0].text));
    QVERIFY(m_asked[0].text.contains(QStringLiteral("broken.nereid")));
    QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("no ball has id 42")));
    // Nothing of it was loaded.
    QCOMPARE(m_window->document()->serialize(), before);
    QCOMPARE(m_window->document()->filePath(), filePath);
    QCOMPARE(m_window->document()->undoStack()->count(), commands);
    QVERIFY(m_window->document()->isModified());

    // Dropping it says the same.
    m_answers = {QMessageBox::Discard, QMessageBox::Ok};
    QVERIFY(sendDrop(m_window.get(), {QUrl::fromLocalFile(path)}));
    QCOMPARE(m_asked.last().icon, QMessageBox::Warning);
    QVERIFY(m_asked.last().text.contains(QStringLiteral("balls[3].parents[0]: no ball has id 42")));
    QCOMPARE(m_window->document()->serialize(), before);
}

void TestMainWindow::everyDofSpinBoxPushesCommand_data()
{
    QTest::addColumn<int>("ball");
    QTest::addColumn<int>("dof");
    QTest::addColumn<int>("component");
    QTest::addColumn<double>("delta");
    QTest::addColumn<QString>("command");
    const auto row =
        [](const char *name, int ball, Dof dof, int component, double delta, const char *command) {
            QTest::newRow(name) << ball << int(dof) << component << delta
                                << QString::fromLatin1(command);
        };
    // The spec example holds one ball of each kind: 0 root, 1 Ball1, 2 Ball2, 3 Ball3.
    row("root translation x", 0, Dof::TranslationX, 0, 0.25, "Set translation.x");
    row("root translation y", 0, Dof::TranslationY, 0, -0.25, "Set translation.y");
    row("root translation z", 0, Dof::TranslationZ, 0, 0.5, "Set translation.z");
    row("root rotation x", 0, Dof::Rotation, 0, 5, "Set Rotation");
    row("root rotation y", 0, Dof::Rotation, 1, 5, "Set Rotation");
    row("root rotation z", 0, Dof::Rotation, 2, 5, "Set Rotation");
    row("root radius", 0, Dof::Radius, 0, 0.05, "Set radius");
    row("ball1 theta1", 1, Dof::Theta1, 0, 5, "Set theta1");
    row("ball1 theta2 (animated)", 1, Dof::Theta2, 0, 3, "Set theta2");
    row("ball1 radius", 1, Dof::Radius, 0, -0.05, "Set radius");
    row("ball2 phi", 2, Dof::Phi, 0, 10, "Set phi");
    row("ball2 radius", 2, Dof::Radius, 0, -0.05, "Set radius");
    row("ball3 radius", 3, Dof::Radius, 0, -0.05, "Set radius");
}

void TestMainWindow::everyDofSpinBoxPushesCommand()
{
    QFETCH(int, ball);
    QFETCH(int, dof);
    QFETCH(int, component);
    QFETCH(double, delta);
    QFETCH(QString, command);
    QVERIFY(m_window->openFile(kSpecExample, true));
    Document *document = m_window->document();
    document->setFrame(6);
    document->setSelection({ball});
    auto *properties = m_window->findChild<PropertiesDock *>();
    QDoubleSpinBox *spin = properties->spinBox(Dof(dof), component);
    QVERIFY2(spin, "no spin box for that DOF");
    const QByteArray before = document->serialize();
    const int slot = document->graph().slotOf(ball);
    const Eigen::Vector3d center = document->pose().centers[slot];
    const double value = spin->value() + delta;
    spin->setValue(value);

    QUndoStack *stack = document->undoStack();
    QCOMPARE(stack->count(), 1);
    QCOMPARE(stack->text(0), command);
    QVERIFY(document->serialize() != before);
    const Ball &edited = *document->graph().find(ball);
    if (Dof(dof) == Dof::Rotation) {
        // The root turned: ball 1 moved around it.
        QVERIFY(!edited.rotation.evaluate(6).isApprox(Eigen::Quaterniond::Identity()));
    } else {
        QVERIFY(qAbs(edited.channel(Dof(dof))->evaluate(6) - value) < 1e-9);
    }
    QVERIFY(Dof(dof) == Dof::Rotation || document->pose().centers[slot] != center
            || Dof(dof) == Dof::Radius || ball == 0);
    // The spin box shows the document's value; undo restores everything.
    QCOMPARE(spin->value(), value);
    stack->undo();
    QCOMPARE(document->serialize(), before);
}

void TestMainWindow::viewportRedrawsOnlyOnChange()
{
    Viewport *viewport = m_window->viewport();
    QVERIFY2(viewport, "no OpenGL 3.3 on this display");
    QTest::qWait(100);
    const int painted = viewport->paintCount();
    QVERIFY(painted > 0);
    // Idle: no frame is drawn.
    QTest::qWait(300);
    QCOMPARE(viewport->paintCount(), painted);
    // A selection change redraws once and sends the GPU only one ball's colour — the span over
    // its four quad vertices (each 10 floats: corner, sphere, colour) — not the 99 balls.
    constexpr qint64 ballVertexFloats = 4 * 10;
    m_window->document()->setSelection({5});
    QTRY_VERIFY(viewport->paintCount() > painted);
    QVERIFY(viewport->lastUploadBytes() > 0);
    QVERIFY2(viewport->lastUploadBytes() <= qint64(ballVertexFloats * sizeof(float)),
             qPrintable(QString::number(viewport->lastUploadBytes())));
    // A pose edit of a tentacle tip sends that ball and its strut only.
    const int tip
        = m_window->document()->graph().atSlot(m_window->document()->graph().order().back()).id;
    const int before = viewport->paintCount();
    QVERIFY(!m_window->document()->perform(
        setDof(m_window->document()->scene(), tip, Dof::Theta2, 10, false), QStringLiteral("x")));
    QTRY_VERIFY(viewport->paintCount() > before);
    QVERIFY(viewport->lastUploadBytes() > 0);
    QVERIFY2(viewport->lastUploadBytes() <= qint64((ballVertexFloats + 12) * sizeof(float)),
             qPrintable(QString::number(viewport->lastUploadBytes())));
}

void TestMainWindow::displayModeToggle()
{
    Viewport *viewport = m_window->viewport();
    QVERIFY2(viewport, "no OpenGL 3.3 on this display");
    struct Mode
    {
        const char *action;
        Qt::Key key;
        DisplayMode mode;
    };
    const Mode modes[] = {{"actionDisplaySkin", Qt::Key_2, DisplayMode::Skin},
                          {"actionDisplayBoth", Qt::Key_3, DisplayMode::Both},
                          {"actionDisplayWireframe", Qt::Key_4, DisplayMode::Wireframe},
                          {"actionDisplayBalls", Qt::Key_1, DisplayMode::Balls}};
    QCOMPARE(m_window->displayMode(), DisplayMode::Balls);
    // Shortcuts reach the active window only.
    QVERIFY(test::activateAndWait(m_window.get()));
    for (const Mode &mode : modes) {
        QAction *action = m_window->findChild<QAction *>(QString::fromLatin1(mode.action));
        QVERIFY(action);
        QVERIFY(action->isCheckable());
        QCOMPARE(action->shortcut(), QKeySequence(mode.key));
        // Menu / toolbar.
        action->trigger();
        QCOMPARE(m_window->displayMode(), mode.mode);
        QCOMPARE(viewport->displayMode(), mode.mode);
        QVERIFY(action->isChecked());
        // Back to balls, then by the key.
        m_window->setDisplayMode(DisplayMode::Balls);
        viewport->setFocus();
        QTest::keyClick(viewport, mode.key);
        QCOMPARE(viewport->displayMode(), mode.mode);
        QVERIFY(action->isChecked());
    }
    // The skin is drawn where the balls were: wait for the first mesh, compare the frames.
    const QPoint at = viewport->project(m_window->document()->pose().centers[1]).toPoint();
    const QColor balls = viewport->grabFramebuffer().pixelColor(at);
    m_window->setDisplayMode(DisplayMode::Skin);
    QTRY_VERIFY_WITH_TIMEOUT(viewport->hasSkin(), 120000);
    QTest::qWait(50);
    const QImage skinFrame = viewport->grabFramebuffer();
    const QColor skin = skinFrame.pixelColor(at);
    QVERIFY2(skin != balls, qPrintable(skin.name() + u' ' + balls.name()));
    // The skin's colour is warm (red above blue); the balls' grey is not.
    QVERIFY2(skin.red() > skin.blue() + 20, qPrintable(skin.name()));
    auto *status = m_window->findChild<QLabel *>(QStringLiteral("SkinStatus"));
    QVERIFY(status);
    QVERIFY2(status->text().contains(QStringLiteral("watertight")), qPrintable(status->text()));
    if (!qEnvironmentVariableIsEmpty("NEREID_SCREENSHOT")) {
        // The README's picture: a big view, the mantle selected, balls inside their skin.
        for (QDockWidget *dock : m_window->findChildren<QDockWidget *>())
            if (dock->windowTitle().contains(QStringLiteral("Curve")))
                dock->hide();
        m_window->resize(1500, 900);
        for (QDockWidget *dock : m_window->findChildren<QDockWidget *>())
            if (dock->windowTitle().contains(QStringLiteral("Timeline")))
                m_window->resizeDocks({dock}, {110}, Qt::Vertical);
        m_window->document()->setSelection({1});
        m_window->setDisplayMode(DisplayMode::Both);
        QTest::qWait(300);
        viewport->frameAll();
        QTest::qWait(300);
        m_window->grab().save(qEnvironmentVariable("NEREID_SCREENSHOT"));
    }
}

void TestMainWindow::skinFollowsPoseWithoutBlocking()
{
    Viewport *viewport = m_window->viewport();
    QVERIFY2(viewport, "no OpenGL 3.3 on this display");
    QVERIFY(m_window->openFile(kSpecExample, true));
    m_window->setDisplayMode(DisplayMode::Skin);
    QTRY_VERIFY_WITH_TIMEOUT(viewport->hasSkin(), 120000);
    Document *document = m_window->document();
    auto *liveSkin = m_window->findChild<LiveSkin *>();
    QVERIFY(liveSkin);
    // A burst of pose edits, as a drag makes. Each returns before its skin exists: the build runs
    // on the worker and its result can only arrive later, through the event loop.
    double theta = 0;
    for (int step = 0; step < 20; ++step) {
        theta += 1;
        QVERIFY(!document->perform(
            setDof(document->scene(), 1, Dof::Theta1, theta, false), QStringLiteral("Drag"), 7));
        QVERIFY(!liveSkin->isUpToDate());
        QCoreApplication::processEvents();
    }
    auto *status = m_window->findChild<QLabel *>(QStringLiteral("SkinStatus"));
    QVERIFY(status);
    // The newest pose's skin arrives last and is shown.
    QTRY_VERIFY_WITH_TIMEOUT(liveSkin->isUpToDate(), 120000);
    QVERIFY(status->text().contains(QStringLiteral("faces")));
}

void TestMainWindow::exportSkin_data()
{
    QTest::addColumn<QString>("suffix");
    QTest::newRow("obj") << QStringLiteral("obj");
    QTest::newRow("ply") << QStringLiteral("ply");
    QTest::newRow("stl") << QStringLiteral("stl");
    QTest::newRow("off") << QStringLiteral("off");
}

void TestMainWindow::exportSkin()
{
    QFETCH(QString, suffix);
    // A small creature keeps the (Debug build's) skin quick.
    QVERIFY(m_window->openFile(kSpecExample, true));
    const QString path = m_dir->filePath(QStringLiteral("eel.") + suffix);
    QSignalSpy finished(m_window.get(), &MainWindow::skinExportFinished);
    QVERIFY(m_window->exportSkin(path));
    // The build runs in the background behind a progress dialog.
    auto *progress = m_window->findChild<QProgressDialog *>(QStringLiteral("SkinExportProgress"));
    QVERIFY(progress);
    QVERIFY(progress->isVisible());
    QVERIFY(!m_window->exportSkin(path)); // one at a time
    QVERIFY(finished.wait(180000));
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
    QVERIFY(finished.at(0).at(1).toString().contains(QStringLiteral("faces")));
    QVERIFY(QFileInfo(path).size() > 500);
    QTRY_VERIFY(!m_window->findChild<QProgressDialog *>(QStringLiteral("SkinExportProgress")));
    QVERIFY(m_asked.isEmpty());
    if (suffix == u"obj") {
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray text = file.readAll();
        QVERIFY(text.contains("\nv ") || text.startsWith("v "));
        QVERIFY(text.contains("\nf "));
    }
}

void TestMainWindow::exportSkinRefusesUnknownFormat()
{
    m_answers = {QMessageBox::Ok};
    QVERIFY(!m_window->exportSkin(m_dir->filePath(QStringLiteral("octopus.fbx"))));
    QCOMPARE(m_asked.size(), 1);
    QCOMPARE(m_asked[0].icon, QMessageBox::Warning);
    QVERIFY(m_asked[0].text.contains(QStringLiteral(".stl")));
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
