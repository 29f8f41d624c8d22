#pragma once

#include <QTest>
#include <QWidget>

namespace nereid::test {

/// Asks the window system to activate \a window and waits until it is active, asking again
/// when a request lapses: Xvfb has no window manager, and on a loaded machine (the sanitizer
/// suite runs beside the skin tests) the first request sometimes goes unanswered. Shortcuts
/// reach only the active window, so the GUI tests need this before they press keys.
inline bool activateAndWait(QWidget *window, int attempts = 4)
{
    for (int i = 0; i < attempts; ++i) {
        window->raise();
        window->activateWindow();
        if (QTest::qWaitForWindowActive(window, 5000))
            return true;
    }
    return false;
}

} // namespace nereid::test
