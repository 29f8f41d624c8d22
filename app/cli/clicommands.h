#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace nereid {

/// Exit codes of spec section 7.
enum ExitCode { ExitDone = 0, ExitUsage = 1, ExitInvalidFile = 2, ExitRefused = 3 };

/// What a command printed and its exit code; main() writes them out.
struct CliOutput
{
    int exitCode = ExitDone;
    QByteArray out; ///< results (stdout)
    QByteArray err; ///< messages (stderr)
};

/// Runs `nereid-cli` with \a arguments (without the program name).
CliOutput runCli(const QStringList &arguments);

/// Exit 1 with \a message and a pointer to --help.
CliOutput usageError(const QString &message);
/// Exit 2: \a file could not be read as a document, for \a message.
CliOutput invalidFile(const QString &file, const QString &message);

/// The --help text.
QByteArray cliUsage();

} // namespace nereid
