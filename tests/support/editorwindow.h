#pragma once

#include "app/editor/mainwindow.h"
#include "tests/support/windowactivation.h"
#include "views/viewport.h"

#include <QApplication>
#include <QStandardPaths>
#include <QTest>

namespace nereid::test {

/// Keeps a GUI test's settings, recent files and recovery file in Qt's test locations, under the
/// test's own name, away from the user's. Call it from initTestCase().
inline void useTestSettings(const QString &testName)
{
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("NereidTest"));
    QApplication::setApplicationName(testName);
}

/// Shows \a window at \a size and waits until it is exposed and active with a working viewport:
/// what a test needs before it sends mouse and key events. Returns what went wrong, or nothing.
inline QString showAndActivate(MainWindow &window, const QSize &size)
{
    window.resize(size);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return QStringLiteral("the window was never shown");
    if (!window.viewport())
        return QStringLiteral("no OpenGL 3.3 on this display");
    if (!activateAndWait(&window))
        return QStringLiteral("the window never became active");
    QTest::qWait(50);
    return {};
}

} // namespace nereid::test
