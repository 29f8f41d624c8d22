// nereid-cli: validate, pose, edit, check, skin and render Nereid documents from the command
// line.
#include "app/cli/clicommands.h"

#ifdef NEREID_HAVE_RENDER
#include "app/cli/rendercommand.h"
#include "views/heapreuse.h"

#include <QGuiApplication>
#endif

#include <QCoreApplication>

#include <cstdio>
#include <cstring>
#include <memory>

namespace {

// Only `render` needs a GUI application (for OpenGL); every other command runs without a
// display, and `render` without one reports what it needs instead of aborting in Qt.
std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv)
{
#ifdef NEREID_HAVE_RENDER
    // `render` and `skin --frames` make and free tens of megabytes per frame (Mesa's binning
    // memory, the skin's samples and meshes); handed back to the kernel each time, they are
    // faulted in again: twelve octopus frames through `skin` faulted 46 000 pages against 7 800
    // (2.48-2.75 s against 2.39-2.65, run alternately).
    nereid::keepFreedHeapForReuse();
    if (argc > 1 && std::strcmp(argv[1], "render") == 0 && nereid::renderDisplayAvailable())
        return std::make_unique<QGuiApplication>(argc, argv);
    // Not for `render`, whose renderer runs threads of its own; the skin's threads then take
    // their memory from the heap prepared above.
    nereid::shareHeapAcrossThreads();
#endif
    return std::make_unique<QCoreApplication>(argc, argv);
}

} // namespace

int main(int argc, char **argv)
{
    const std::unique_ptr<QCoreApplication> app = makeApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("nereid-cli"));
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    const nereid::CliOutput output = nereid::runCli(arguments);
    std::fwrite(output.out.constData(), 1, output.out.size(), stdout);
    std::fwrite(output.err.constData(), 1, output.err.size(), stderr);
    std::fflush(stdout);
    return output.exitCode;
}
