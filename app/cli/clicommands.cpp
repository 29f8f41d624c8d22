#include "app/cli/clicommands.h"

#include "app/cli/framerange.h"
#include "model/collisions.h"
#include "model/documentio.h"
#include "model/edits.h"
#include "model/jsonnumber.h"
#include "model/kinematics.h"
#include "model/scene.h"

#ifdef NEREID_HAVE_RENDER
#include "app/cli/rendercommand.h"
#endif

#include <map>
#include <optional>

namespace nereid {

namespace {

/// The command's words split into positionals and `--option value` pairs.
struct Arguments
{
    QStringList positionals;
    std::map<QString, QString> options;
    QString error;
};

/// Splits \a arguments; \a valued lists the options that take a value, \a flags those that don't.
Arguments splitArguments(const QStringList &arguments,
                         const QStringList &valued,
                         const QStringList &flags)
{
    Arguments result;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString &word = arguments[i];
        if (word.startsWith(QLatin1Char('-')) && word.size() > 1 && !parseFrame(word)) {
            QString name = word;
            QString value;
            bool hasValue = false;
            const qsizetype equals = word.indexOf(QLatin1Char('='));
            if (equals > 0) {
                name = word.left(equals);
                value = word.mid(equals + 1);
                hasValue = true;
            }
            if (flags.contains(name)) {
                result.options[name] = QString();
            } else if (valued.contains(name)) {
                if (!hasValue) {
                    if (i + 1 >= arguments.size()) {
                        result.error = QStringLiteral("%1 needs a value").arg(name);
                        return result;
                    }
                    value = arguments[++i];
                }
                result.options[name] = value;
            } else {
                result.error = QStringLiteral("unknown option %1").arg(word);
                return result;
            }
        } else {
            result.positionals << word;
        }
    }
    return result;
}

void appendVector(QByteArray &out, const Eigen::Vector3d &v)
{
    out += '[';
    for (int i = 0; i < 3; ++i) {
        if (i)
            out += ", ";
        appendJsonNumber(out, v[i]);
    }
    out += ']';
}

std::optional<double> frameOption(const Arguments &arguments, QString *error)
{
    const auto it = arguments.options.find(QStringLiteral("--frame"));
    if (it == arguments.options.end())
        return 0.0;
    const auto frame = parseFrame(it->second);
    if (!frame)
        *error = QStringLiteral("--frame needs a number, found \"%1\"").arg(it->second);
    return frame;
}

CliOutput validate(const QStringList &words)
{
    const Arguments arguments = splitArguments(words, {}, {});
    if (!arguments.error.isEmpty())
        return usageError(arguments.error);
    if (arguments.positionals.size() != 1)
        return usageError(QStringLiteral("validate needs exactly one FILE"));
    const LoadResult loaded = loadDocument(arguments.positionals[0]);
    if (!loaded.document)
        return invalidFile(arguments.positionals[0], loaded.error);
    return {};
}

CliOutput pose(const QStringList &words)
{
    const Arguments arguments = splitArguments(words, {QStringLiteral("--frame")}, {});
    if (!arguments.error.isEmpty())
        return usageError(arguments.error);
    if (arguments.positionals.size() != 1)
        return usageError(QStringLiteral("pose needs exactly one FILE"));
    QString error;
    const auto frame = frameOption(arguments, &error);
    if (!frame)
        return usageError(error);
    const LoadResult loaded = loadDocument(arguments.positionals[0]);
    if (!loaded.document)
        return invalidFile(arguments.positionals[0], loaded.error);
    const BallGraph &graph = loaded.document->graph;
    const Pose pose = evaluatePose(graph, *frame);

    CliOutput output;
    QByteArray &out = output.out;
    out.reserve(graph.size() * 200 + 64);
    out += "{\"frame\": ";
    appendJsonNumber(out, *frame);
    out += ", \"balls\": [";
    bool first = true;
    for (int slot : graph.order()) {
        out += first ? "\n  " : ",\n  ";
        first = false;
        out += "{\"id\": ";
        appendJsonNumber(out, graph.atSlot(slot).id);
        out += ", \"center\": ";
        appendVector(out, pose.centers[slot]);
        out += ", \"radius\": ";
        appendJsonNumber(out, pose.radii[slot]);
        out += ", \"axes\": [";
        for (int axis = 0; axis < 3; ++axis) {
            if (axis)
                out += ", ";
            appendVector(out, pose.axes[slot].col(axis));
        }
        out += "], \"satisfied\": ";
        out += pose.satisfied[slot] ? "true" : "false";
        out += '}';
    }
    out += first ? "]}\n" : "\n]}\n";
    return output;
}

CliOutput edit(const QStringList &words)
{
    const Arguments arguments = splitArguments(
        words, {QStringLiteral("--frame"), QStringLiteral("-o"), QStringLiteral("--output")}, {});
    if (!arguments.error.isEmpty())
        return usageError(arguments.error);
    const QStringList &positionals = arguments.positionals;
    if (positionals.size() < 2 || positionals.size() > 3)
        return usageError(QStringLiteral("edit needs FILE OP [BALL_ID]"));
    const auto operation = editOperationFromName(positionals[1]);
    if (!operation)
        return usageError(QStringLiteral("unknown edit \"%1\" (use add, insert, delete, triplet, "
                                         "quadruplet, smooth or unsmooth)")
                              .arg(positionals[1]));
    std::optional<int> ballId;
    if (positionals.size() == 3) {
        bool ok = false;
        const int id = positionals[2].toInt(&ok);
        if (!ok)
            return usageError(
                QStringLiteral("BALL_ID must be a whole number, found \"%1\"").arg(positionals[2]));
        ballId = id;
    } else if (*operation != EditOperation::Smooth && *operation != EditOperation::Unsmooth) {
        return usageError(QStringLiteral("%1 needs a BALL_ID").arg(positionals[1]));
    }
    QString output;
    for (const char *name : {"-o", "--output"}) {
        const auto it = arguments.options.find(QString::fromLatin1(name));
        if (it != arguments.options.end())
            output = it->second;
    }
    if (output.isEmpty())
        return usageError(QStringLiteral("edit needs -o OUT"));
    QString error;
    const auto frame = frameOption(arguments, &error);
    if (!frame)
        return usageError(error);

    LoadResult loaded = loadDocument(positionals[0]);
    if (!loaded.document)
        return invalidFile(positionals[0], loaded.error);
    DocumentData &document = *loaded.document;
    Scene scene(std::move(document.graph), *frame);
    const EditResult result = runEdit(scene, *operation, ballId);
    if (const auto refusal = applyEdit(scene, result)) {
        CliOutput refused;
        refused.exitCode = ExitRefused;
        refused.err = "nereid-cli: " + positionals[1].toUtf8()
                      + " refused: " + refusal->reason.toUtf8() + "\n";
        return refused;
    }
    document.graph = scene.takeGraph();
    if (!saveDocument(document, output, &error)) {
        CliOutput failed;
        failed.exitCode = ExitUsage;
        failed.err = "nereid-cli: " + error.toUtf8() + "\n";
        return failed;
    }
    return {};
}

CliOutput collisions(const QStringList &words)
{
    const Arguments arguments
        = splitArguments(words, {QStringLiteral("--frame"), QStringLiteral("--frames")}, {});
    if (!arguments.error.isEmpty())
        return usageError(arguments.error);
    if (arguments.positionals.size() != 1)
        return usageError(QStringLiteral("collisions needs exactly one FILE"));
    std::vector<double> frames{0.0};
    const auto range = arguments.options.find(QStringLiteral("--frames"));
    if (range != arguments.options.end()) {
        if (arguments.options.count(QStringLiteral("--frame")))
            return usageError(QStringLiteral("give --frame or --frames, not both"));
        const auto parsed = parseFrameRange(range->second);
        if (!parsed)
            return usageError(QStringLiteral("--frames needs A:B with whole frames A ≤ B, found "
                                             "\"%1\"")
                                  .arg(range->second));
        frames = *parsed;
    } else {
        QString error;
        const auto frame = frameOption(arguments, &error);
        if (!frame)
            return usageError(error);
        frames = {*frame};
    }
    const LoadResult loaded = loadDocument(arguments.positionals[0]);
    if (!loaded.document)
        return invalidFile(arguments.positionals[0], loaded.error);
    const BallGraph &graph = loaded.document->graph;

    CliOutput output;
    QByteArray &out = output.out;
    out += "{\"frames\": [";
    bool firstFrame = true;
    for (double frame : frames) {
        const auto pairs = collidingPairs(graph, evaluatePose(graph, frame));
        if (pairs.empty())
            continue;
        out += firstFrame ? "\n  " : ",\n  ";
        firstFrame = false;
        out += "{\"frame\": ";
        appendJsonNumber(out, frame);
        out += ", \"pairs\": [";
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            if (i)
                out += ", ";
            out += '[';
            appendJsonNumber(out, pairs[i].first);
            out += ", ";
            appendJsonNumber(out, pairs[i].second);
            out += ']';
        }
        out += "]}";
    }
    out += firstFrame ? "]}\n" : "\n]}\n";
    return output;
}

} // namespace

CliOutput usageError(const QString &message)
{
    CliOutput output;
    output.exitCode = ExitUsage;
    output.err = "nereid-cli: " + message.toUtf8() + "\nTry 'nereid-cli --help'.\n";
    return output;
}

CliOutput invalidFile(const QString &file, const QString &message)
{
    CliOutput output;
    output.exitCode = ExitInvalidFile;
    output.err = file.toUtf8() + ": " + message.toUtf8() + "\n";
    return output;
}

QByteArray cliUsage()
{
    return "Usage: nereid-cli COMMAND ...\n"
           "Work with Nereid ball-model documents (.nereid) without the editor.\n"
           "\n"
           "Commands:\n"
           "  validate FILE                       check a document; prints nothing when valid\n"
           "  pose FILE [--frame F]               print every ball's centre, radius and axes\n"
           "  edit FILE OP [BALL_ID] [--frame F] -o OUT\n"
           "                                      OP: add insert delete triplet quadruplet\n"
           "                                      smooth unsmooth; writes the edited document\n"
           "  collisions FILE [--frame F | --frames A:B]\n"
           "                                      list colliding pairs per frame\n"
           "  swim FILE --chain ID --style STYLE -o OUT [--period F | --speed U [--strouhal S]]\n"
           "       [--amplitude A] [--wavelength L] [--keys N] [--dof theta1|theta2]\n"
           "                                      write a cyclic swim on a chain; STYLE is\n"
           "                                      anguilliform, carangiform, thunniform,\n"
           "                                      octopus-arm or jellyfish-bell\n"
#ifdef NEREID_HAVE_SKIN
           "  skin FILE [--frame F | --frames A:B] [-o OUT] [--no-preserve-volume]\n"
           "       [--resolution R]               build the watertight skin mesh; OUT is .obj,\n"
           "                                      .ply, .stl or .off (with %04d for --frames)\n"
#endif
#ifdef NEREID_HAVE_RENDER
           "  render FILE [--frame F | --frames A:B] -o OUT [--size WxH] [--skin]\n"
           "                                      draw frames as images (OUT e.g. "
           "frame_%04d.png);\n"
           "                                      needs a display with OpenGL 3.3 (xvfb-run -a)\n"
#endif
           "\n"
           "FILE may be a Qt resource, e.g. :/creatures/octopus.nereid (built in).\n"
           "Exit codes: 0 done, 1 bad usage, 2 invalid input file, 3 edit refused.\n";
}

#ifdef NEREID_HAVE_SKIN
CliOutput skinCommand(const QStringList &words);
#endif

CliOutput swimCommand(const QStringList &words);

CliOutput runCli(const QStringList &arguments)
{
    if (arguments.isEmpty())
        return usageError(QStringLiteral("no command given"));
    const QString command = arguments.front();
    const QStringList rest = arguments.mid(1);
    if (command == QLatin1String("--help") || command == QLatin1String("-h")
        || command == QLatin1String("help")) {
        CliOutput output;
        output.out = cliUsage();
        return output;
    }
    if (rest.contains(QStringLiteral("--help")) || rest.contains(QStringLiteral("-h"))) {
        CliOutput output;
        output.out = cliUsage();
        return output;
    }
    if (command == QLatin1String("validate"))
        return validate(rest);
    if (command == QLatin1String("pose"))
        return pose(rest);
    if (command == QLatin1String("edit"))
        return edit(rest);
    if (command == QLatin1String("collisions"))
        return collisions(rest);
    if (command == QLatin1String("swim"))
        return swimCommand(rest); // app/cli/swimcommand.cpp
#ifdef NEREID_HAVE_SKIN
    if (command == QLatin1String("skin"))
        return skinCommand(rest);
#endif
#ifdef NEREID_HAVE_RENDER
    if (command == QLatin1String("render"))
        return renderCommand(rest);
#endif
    return usageError(QStringLiteral("unknown command \"%1\"").arg(command));
}

} // namespace nereid
