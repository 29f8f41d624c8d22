// `nereid-cli swim`: writes a swim cycle on a chain (model/swimedit.h) and saves the document.
#include "app/cli/clicommands.h"

#include "model/documentio.h"
#include "model/swimedit.h"

#include <cmath>
#include <map>

namespace nereid {

namespace {

CliOutput swimError(int code, const QString &message)
{
    CliOutput output;
    output.exitCode = code;
    output.err = "nereid-cli swim: " + message.toUtf8() + "\n";
    return output;
}

} // namespace

/// swim FILE --chain ID --style STYLE -o OUT [--period FRAMES | --speed BL_PER_S
/// [--strouhal ST]] [--amplitude BL] [--wavelength BL] [--keys N] [--dof theta1|theta2]
/// [--start F]
CliOutput swimCommand(const QStringList &words)
{
    static const QStringList valued = {QStringLiteral("--chain"),
                                       QStringLiteral("--style"),
                                       QStringLiteral("-o"),
                                       QStringLiteral("--period"),
                                       QStringLiteral("--speed"),
                                       QStringLiteral("--strouhal"),
                                       QStringLiteral("--amplitude"),
                                       QStringLiteral("--wavelength"),
                                       QStringLiteral("--keys"),
                                       QStringLiteral("--dof"),
                                       QStringLiteral("--start")};
    QStringList positionals;
    std::map<QString, QString> options;
    for (qsizetype i = 0; i < words.size(); ++i) {
        if (valued.contains(words[i])) {
            if (i + 1 >= words.size())
                return swimError(ExitUsage, QStringLiteral("%1 needs a value").arg(words[i]));
            options[words[i]] = words[i + 1];
            ++i;
        } else if (words[i].startsWith(u'-') && words[i].size() > 1) {
            return swimError(ExitUsage, QStringLiteral("unknown option %1").arg(words[i]));
        } else {
            positionals << words[i];
        }
    }
    if (positionals.size() != 1)
        return swimError(ExitUsage, QStringLiteral("needs exactly one FILE"));
    for (const char *required : {"--chain", "--style", "-o"})
        if (!options.count(QString::fromLatin1(required)))
            return swimError(ExitUsage,
                             QStringLiteral("%1 is required").arg(QLatin1String(required)));

    const auto number = [&](const char *name, double fallback, bool *ok) {
        const auto it = options.find(QString::fromLatin1(name));
        if (it == options.end())
            return fallback;
        bool parsed = false;
        const double value = it->second.toDouble(&parsed);
        if (!parsed || !std::isfinite(value))
            *ok = false;
        return value;
    };
    const auto style = swimStyleFromName(options[QStringLiteral("--style")].toStdString());
    if (!style)
        return swimError(ExitUsage,
                         QStringLiteral("unknown --style \"%1\" (anguilliform, carangiform, "
                                        "thunniform, octopus-arm, jellyfish-bell)")
                             .arg(options[QStringLiteral("--style")]));
    Dof dof = Dof::Theta2;
    if (options.count(QStringLiteral("--dof"))) {
        const QString name = options[QStringLiteral("--dof")];
        if (name == QLatin1String("theta1"))
            dof = Dof::Theta1;
        else if (name != QLatin1String("theta2"))
            return swimError(ExitUsage, QStringLiteral("--dof is theta1 or theta2"));
    }

    const QString file = positionals.front();
    LoadResult loaded = loadDocument(file);
    if (!loaded.document) {
        CliOutput output;
        output.exitCode = ExitInvalidFile;
        output.err = file.toUtf8() + ": " + loaded.error.toUtf8() + "\n";
        return output;
    }
    DocumentData data = std::move(*loaded.document);

    bool ok = true;
    SwimParameters params;
    params.style = *style;
    params.tailAmplitude = number("--amplitude", 0.2, &ok);
    params.wavelength = number("--wavelength", 0, &ok);
    params.keysPerCycle = int(number("--keys", 8, &ok));
    params.startFrame = number("--start", data.firstFrame, &ok);
    const double chainId = number("--chain", -1, &ok);
    params.period = number("--period", data.lastFrame - data.firstFrame, &ok);
    if (options.count(QStringLiteral("--speed")) && !options.count(QStringLiteral("--period"))) {
        const double speed = number("--speed", 1, &ok);
        const double strouhal = number("--strouhal", 0.3, &ok);
        if (strouhal < 0.2 || strouhal > 0.4)
            return swimError(ExitUsage, QStringLiteral("--strouhal should be in 0.2–0.4"));
        if (!(speed > 0))
            return swimError(ExitUsage, QStringLiteral("--speed must be positive"));
        params.period = periodFromStrouhal(strouhal, speed, params.tailAmplitude, data.fps);
    }
    if (!ok)
        return swimError(ExitUsage,
                         QStringLiteral("a numeric option has a value that is not a number"));

    Scene scene(std::move(data.graph), params.startFrame);
    const EditResult edit = generateSwimCycle(scene, int(chainId), params, dof);
    if (edit.isRefused())
        return swimError(ExitRefused, edit.refusal->reason);
    if (std::optional<Refusal> refusal = applyEdit(scene, edit))
        return swimError(ExitRefused, refusal->reason);
    data.graph = scene.takeGraph();
    QString error;
    if (!saveDocument(data, options[QStringLiteral("-o")], &error))
        return swimError(ExitInvalidFile, error);
    CliOutput output;
    output.out = QStringLiteral("{\"chain\": %1, \"period\": %2}\n")
                     .arg(int(chainId))
                     .arg(params.period)
                     .toUtf8();
    return output;
}

} // namespace nereid
