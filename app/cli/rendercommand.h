#pragma once

#include "app/cli/clicommands.h"

#include <QStringList>

namespace nereid {

/// Whether the environment names a display the renderer could use (X11, Wayland, or a Qt
/// platform chosen by hand). main() makes a QGuiApplication for `render` only then, because
/// QGuiApplication aborts without one.
bool renderDisplayAvailable();

/// `nereid-cli render` (arguments after the command name). Needs a QGuiApplication; without one
/// it exits 1 saying what it needs.
CliOutput renderCommand(const QStringList &words);

} // namespace nereid
