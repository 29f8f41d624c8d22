#include "app/editor/mainwindow.h"
#include "views/heapreuse.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

int main(int argc, char *argv[])
{
    nereid::keepFreedHeapForReuse();
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Nereid"));
    QApplication::setApplicationName(QStringLiteral("Nereid"));
    QApplication::setApplicationVersion(QStringLiteral("0.1"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Nereid: creatures of touching balls"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A .nereid document"));
    parser.process(app);

    nereid::MainWindow window;
    const QStringList files = parser.positionalArguments();
    window.openFile(files.isEmpty() ? QStringLiteral(":/creatures/octopus.nereid") : files.front());
    window.show();
    window.offerRecovery();
    return app.exec();
}
