// nereid-cli: validate, pose, edit, check and skin Nereid documents from the command line.
#include "app/cli/clicommands.h"

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("nereid-cli"));
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    const nereid::CliOutput output = nereid::runCli(arguments);
    std::fwrite(output.out.constData(), 1, output.out.size(), stdout);
    std::fwrite(output.err.constData(), 1, output.err.size(), stderr);
    std::fflush(stdout);
    return output.exitCode;
}
