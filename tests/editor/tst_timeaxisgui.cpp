#include "app/editor/mainwindow.h"
#include "tests/support/editorwindow.h"
#include "views/curveeditordock.h"
#include "views/curveeditorwidget.h"
#include "views/timeaxis.h"
#include "views/timelinedock.h"
#include "views/timelinewidget.h"

#include <QApplication>
#include <QSplitter>
#include <QStandardPaths>
#include <QTest>
#include <QWheelEvent>

#include <cmath>

using namespace nereid;

/// The timeline and the curve editor docked one above the other in the real window share one
/// time axis: the current-frame cursor each of them paints sits at the same screen x, whatever
/// the frame, after zooming or panning either of them, and after the curve editor's channel
/// list is resized.
class TestTimeAxisGui : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void cursorsLineUp_data();
    void cursorsLineUp();
    void fitShowsRangeInBoth();

private:
    std::unique_ptr<MainWindow> m_window;
};

namespace {

const QColor kCursor(70, 130, 230);

/// The global x of the cursor line \a widget paints, found in its pixels along row \a y
/// (NaN when there is none).
double paintedCursorX(QWidget *widget, int y)
{
    const QImage image = widget->grab().toImage();
    const qreal dpr = image.devicePixelRatio();
    double sum = 0;
    int count = 0;
    for (int px = 0; px < image.width(); ++px)
        if (image.pixelColor(px, int(y * dpr)) == kCursor) {
            sum += px / dpr;
            ++count;
        }
    if (count == 0)
        return std::nan("");
    return widget->mapToGlobal(QPointF(sum / count, 0)).x();
}

void wheel(QWidget *widget, QPoint at, int delta, Qt::KeyboardModifiers modifiers)
{
    QWheelEvent event(at,
                      widget->mapToGlobal(at),
                      QPoint(),
                      QPoint(0, delta),
                      Qt::NoButton,
                      modifiers,
                      Qt::NoScrollPhase,
                      false);
    QApplication::sendEvent(widget, &event);
}

} // namespace

void TestTimeAxisGui::initTestCase()
{
    test::useTestSettings(QStringLiteral("tst_timeaxisgui"));
}

void TestTimeAxisGui::init()
{
    m_window = std::make_unique<MainWindow>();
    QVERIFY(m_window->openFile(QStringLiteral(":/creatures/octopus.nereid"), true));
    const QString failed = test::showAndActivate(*m_window, {1400, 1000});
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
    m_window->document()->setSelection({3}); // an arm's first ball: animated
    QTest::qWait(50);
}

void TestTimeAxisGui::cleanup()
{
    m_window.reset();
}

void TestTimeAxisGui::cursorsLineUp_data()
{
    QTest::addColumn<QString>("gesture");
    QTest::addColumn<double>("frame");
    for (const char *gesture : {"none",
                                "zoom timeline",
                                "zoom curve editor time",
                                "pan curve editor",
                                "pan timeline",
                                "wider channel list"})
        for (double frame : {0.0, 11.0, 30.0})
            QTest::newRow(
                qPrintable(QStringLiteral("%1, frame %2").arg(QLatin1String(gesture)).arg(frame)))
                << QString::fromLatin1(gesture) << frame;
}

void TestTimeAxisGui::cursorsLineUp()
{
    QFETCH(QString, gesture);
    QFETCH(double, frame);
    TimelineWidget *timeline = m_window->timelineDock()->timeline();
    CurveEditorWidget *curves = m_window->curveEditorDock()->editor();
    QVERIFY(timeline->isVisible() && curves->isVisible());
    // Docked one above the other: the two overlap horizontally, but start at different x.
    QVERIFY(std::abs(TimeAxis::origin(curves) - TimeAxis::origin(timeline)) > 50);

    const QPoint middle(curves->width() / 2, curves->height() / 2);
    if (gesture == QLatin1String("zoom timeline")) {
        wheel(timeline, QPoint(timeline->width() / 3, 40), 240, Qt::NoModifier);
    } else if (gesture == QLatin1String("zoom curve editor time")) {
        wheel(curves, middle, -360, Qt::ControlModifier);
    } else if (gesture == QLatin1String("pan curve editor")) {
        QTest::mousePress(curves, Qt::MiddleButton, Qt::NoModifier, middle);
        QTest::mouseMove(curves, middle + QPoint(-40, 0));
        QTest::mouseMove(curves, middle + QPoint(-90, 5));
        QTest::mouseRelease(curves, Qt::MiddleButton, Qt::NoModifier, middle + QPoint(-90, 5));
    } else if (gesture == QLatin1String("pan timeline")) {
        wheel(timeline, QPoint(timeline->width() / 2, 40), -120, Qt::ShiftModifier);
    } else if (gesture == QLatin1String("wider channel list")) {
        auto *splitter = qobject_cast<QSplitter *>(curves->parentWidget());
        QVERIFY(splitter);
        const QList<int> sizes = splitter->sizes();
        splitter->setSizes({sizes[0] + 150, sizes[1] - 150});
    }
    m_window->document()->setFrame(frame);
    QTest::qWait(20);

    // Where the shared axis puts the frame, and where each view paints its cursor: there, or
    // nowhere when the frame is outside the view (left of the curve editor's plot, say).
    const double expected = timeline->mapToGlobal(QPointF(timeline->diamondPos(frame).x(), 0)).x();
    int shownInBoth = 0;
    for (QWidget *view : {static_cast<QWidget *>(timeline), static_cast<QWidget *>(curves)}) {
        const double painted = paintedCursorX(view, view == timeline ? view->height() - 3 : 3);
        const double local = view->mapFromGlobal(QPointF(expected, 0)).x();
        const bool inside = local >= 2 && local <= view->width() - 2;
        const QString what = QStringLiteral("%1: frame %2 painted at x %3, the axis says %4")
                                 .arg(QLatin1String(view->metaObject()->className()))
                                 .arg(frame)
                                 .arg(painted)
                                 .arg(expected);
        if (inside) {
            QVERIFY2(std::abs(painted - expected) <= 1.5, qPrintable(what));
            ++shownInBoth;
        } else {
            QVERIFY2(!std::isfinite(painted), qPrintable(what));
        }
    }
    // Most cases show the frame in both: then the two cursors are one above the other.
    if (gesture == QLatin1String("none") || gesture == QLatin1String("wider channel list"))
        QCOMPARE(shownInBoth, 2);
}

void TestTimeAxisGui::fitShowsRangeInBoth()
{
    // After fitting, the document's whole range is inside both plots.
    TimelineWidget *timeline = m_window->timelineDock()->timeline();
    CurveEditorWidget *curves = m_window->curveEditorDock()->editor();
    timeline->frameRange();
    const Document *document = m_window->document();
    for (double frame : {document->firstFrame(), document->lastFrame()}) {
        for (QWidget *view : {static_cast<QWidget *>(timeline), static_cast<QWidget *>(curves)}) {
            const double globalX
                = timeline->mapToGlobal(QPointF(timeline->diamondPos(frame).x(), 0)).x();
            const double local = view->mapFromGlobal(QPointF(globalX, 0)).x();
            QVERIFY2(local >= 0 && local <= view->width(),
                     qPrintable(QStringLiteral("frame %1 at %2 of %3 in %4")
                                    .arg(frame)
                                    .arg(local)
                                    .arg(view->width())
                                    .arg(QLatin1String(view->metaObject()->className()))));
        }
    }
}

QTEST_MAIN(TestTimeAxisGui)
#include "tst_timeaxisgui.moc"
