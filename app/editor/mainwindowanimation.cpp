// The animation part of the main window: timeline and curve editor docks, the Animation menu.
// Kept apart from mainwindow.cpp so the two can change independently.
#include "app/editor/mainwindow.h"

#include "views/collisionsdock.h"
#include "views/curveeditordock.h"
#include "views/curveeditorwidget.h"
#include "views/timeaxis.h"
#include "views/timelinedock.h"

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

} // namespace nereid
