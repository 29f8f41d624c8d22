// The animation part of the main window: timeline and curve editor docks, the Animation menu.
// Kept apart from mainwindow.cpp so the two can change independently.
#include "app/editor/mainwindow.h"

#include "views/collisionsdock.h"
#include "views/curveeditordock.h"
#include "views/curveeditorwidget.h"
#include "views/swimcycledialog.h"
#include "views/timeaxis.h"
#include "views/timelinedock.h"

#include "model/swimedit.h"

#include <QAction>
#include <QMenuBar>
#include <QStatusBar>

namespace nereid {

void MainWindow::createAnimationUi()
{
    m_timeAxis = new TimeAxis(this);
    m_timeline = new TimelineDock(m_timeAxis, this);
    m_curveEditor = new CurveEditorDock(m_timeAxis, this);
    m_timeline->setDocument(m_document);
    m_curveEditor->setDocument(m_document);
    addDockWidget(Qt::BottomDockWidgetArea, m_curveEditor);
    splitDockWidget(m_curveEditor, m_timeline, Qt::Vertical);
    resizeDocks({m_curveEditor, m_timeline}, {280, 100}, Qt::Vertical);

    QMenu *animation = menuBar()->addMenu(tr("&Animation"));
    animation->setToolTipsVisible(true);
    for (QAction *action : m_timeline->playbackActions()) {
        animation->addAction(action);
        QMainWindow::addAction(action); // the shortcuts work wherever the focus is
    }
    if (auto *autoKey = findChild<QAction *>(QStringLiteral("actionAutoKey"))) {
        animation->addSeparator();
        animation->addAction(autoKey);
    }
    // The swim-cycle generator acts on the chain from the current ball.
    animation->addSeparator();
    QAction *swim = addAction(animation,
                              QStringLiteral("actionSwimCycle"),
                              tr("S&wim Cycle…"),
                              QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W),
                              tr("Write a looping swim (a travelling body wave) on the chain from "
                                 "the selected ball to its tip"));
    const auto updateSwim = [this, swim] { swim->setEnabled(m_document->currentBall() >= 0); };
    connect(m_document, &Document::selectionChanged, swim, updateSwim);
    connect(m_document, &Document::documentReset, swim, updateSwim);
    updateSwim();
    connect(swim, &QAction::triggered, this, [this] { openSwimCycleDialog(); });

    // Collisions over time: every whole frame of the range, listed in a dock.
    auto *collisions = new CollisionsDock(this);
    collisions->setDocument(m_document);
    addDockWidget(Qt::RightDockWidgetArea, collisions);
    collisions->hide();
    animation->addSeparator();
    QAction *check = animation->addAction(tr("Check Animation for &Collisions"));
    check->setObjectName(QStringLiteral("actionCheckAnimationCollisions"));
    check->setToolTip(tr("Look for colliding balls at every whole frame of the animation"));
    connect(check, &QAction::triggered, this, [this, collisions] {
        collisions->show();
        collisions->raise();
        const int frames = collisions->checkAnimation();
        if (frames >= 0)
            statusBar()->showMessage(frames == 0 ? tr("No collisions at any frame")
                                                 : tr("Collisions at %n frame(s)", nullptr, frames),
                                     6000);
    });
    animation->addSeparator();
    animation->addAction(m_timeline->toggleViewAction());
    animation->addAction(m_curveEditor->toggleViewAction());
    animation->addAction(collisions->toggleViewAction());
}

SwimCycleDialog *MainWindow::openSwimCycleDialog()
{
    if (m_document->currentBall() < 0) {
        statusBar()->showMessage(tr("Select the ball the swim starts at (a tail, an arm) first"),
                                 6000);
        return nullptr;
    }
    if (m_swimDialog)
        m_swimDialog->close();
    m_swimDialog = new SwimCycleDialog(m_document, m_document->currentBall(), this);
    m_swimDialog->setAttribute(Qt::WA_DeleteOnClose);
    // A refusal reaches the status bar through Document::editRefused.
    connect(m_swimDialog, &QDialog::accepted, this, [this, dialog = m_swimDialog.data()] {
        const auto balls = swimChainBalls(m_document->graph(), dialog->chainStart()).size();
        statusBar()->showMessage(
            tr("Swim cycle written on %n ball(s) (one undo step)", nullptr, int(balls)), 6000);
    });
    m_swimDialog->open();
    return m_swimDialog;
}

} // namespace nereid
