// `nereid-cli skin`: the watertight skin of one frame or of a range of frames (spec section 7).
#include "app/cli/clicommands.h"
#include "app/cli/framerange.h"
#include "model/documentio.h"
#include "model/jsonnumber.h"
#include "model/kinematics.h"
#include "skin/buildskin.h"
#include "skin/meshexport.h"
#include "skin/poseinput.h"

#include <QFileInfo>

namespace nereid {

namespace {

void appendStats(QByteArray &out, const SkinMesh &skin, const double *frame)
{
    out += '{';
    if (frame) {
        out += "\"frame\": ";
        appendJsonNumber(out, *frame);
        out += ", ";
    }
    out += "\"vertices\": ";
    appendJsonNumber(out, static_cast<double>(skin.mesh.n_vertices()));
    out += ", \"faces\": ";
    appendJsonNumber(out, static_cast<double>(skin.mesh.n_faces()));
    out += ", \"watertight\": ";
    out += skin.watertight ? "true" : "false";
    out += ", \"volume\": ";
    appendJsonNumber(out, skin.volume);
    out += ", \"target_volume\": ";
    appendJsonNumber(out, skin.targetVolume);
    out += ", \"alpha\": ";
    appendJsonNumber(out, skin.alpha);
    out += ", \"ms\": ";
    appendJsonNumber(out, std::round(skin.ms * 10) / 10);
    out += '}';
}

} // namespace

CliOutput skinCommand(const QStringList &words)
{
    QStringList positionals;
    QString output, frameText, rangeText, resolutionText;
    bool preserveVolume = true;
    for (qsizetype i = 0; i < words.size(); ++i) {
        const QString &word = words[i];
        auto takeValue = [&](QString *into) {
            if (i + 1 >= words.size())
                return false;
            *into = words[++i];
            return true;
        };
        if (word == QLatin1String("-o") || word == QLatin1String("--output")) {
            if (!takeValue(&output))
                return usageError(QStringLiteral("%1 needs a file name").arg(word));
        } else if (word == QLatin1String("--frame")) {
            if (!takeValue(&frameText))
                return usageError(QStringLiteral("--frame needs a number"));
        } else if (word == QLatin1String("--frames")) {
            if (!takeValue(&rangeText))
                return usageError(QStringLiteral("--frames needs A:B"));
        } else if (word == QLatin1String("--resolution")) {
            if (!takeValue(&resolutionText))
                return usageError(QStringLiteral("--resolution needs a number"));
        } else if (word == QLatin1String("--no-preserve-volume")) {
            preserveVolume = false;
        } else if (word.startsWith(QLatin1Char('-')) && word.size() > 1) {
            return usageError(QStringLiteral("unknown option %1").arg(word));
        } else {
            positionals << word;
        }
    }
    if (positionals.size() != 1)
        return usageError(QStringLiteral("skin needs exactly one FILE"));
    QString error;
    const auto parsedFrames = parseFrameOptions(frameText, rangeText, &error);
    if (!parsedFrames)
        return usageError(error);
    const std::vector<double> &frames = *parsedFrames;
    const bool range = !rangeText.isEmpty();
    if (range) {
        if (!output.isEmpty() && !output.contains(QLatin1String("%04d")))
            return usageError(QStringLiteral("with --frames, OUT must hold %04d (e.g. "
                                             "skin_%04d.obj) to make one file per frame"));
    }
    SkinOptions options;
    if (!resolutionText.isEmpty()) {
        bool ok = false;
        options.resolution = resolutionText.toDouble(&ok);
        if (!ok || !(options.resolution >= 0.1 && options.resolution <= 8))
            return usageError(QStringLiteral("--resolution needs a number from 0.1 to 8, "
                                             "found \"%1\"")
                                  .arg(resolutionText));
    }
    CliOutput result;
    if (options.resolution < kCoarsestResolution)
        result.err += QStringLiteral("nereid-cli: --resolution %1 is coarser than the skin can be "
                                     "closed at; building at %2\n")
                          .arg(resolutionText)
                          .arg(kCoarsestResolution)
                          .toUtf8();
    if (!output.isEmpty()) {
        const QString suffix = QFileInfo(output).suffix().toLower();
        if (suffix != QLatin1String("obj") && suffix != QLatin1String("ply")
            && suffix != QLatin1String("stl") && suffix != QLatin1String("off"))
            return usageError(
                QStringLiteral("OUT must end in .obj, .ply, .stl or .off, found \"%1\"")
                    .arg(output));
    }

    const LoadResult loaded = loadDocument(positionals[0]);
    if (!loaded.document)
        return invalidFile(positionals[0], loaded.error);
    const BallGraph &graph = loaded.document->graph;
    // The document's "skin": {"preserve_volume": false} turns the search off as the flag does.
    options.preserveVolume = preserveVolume && loaded.document->preserveVolume;
    if (range)
        result.out += "{\"frames\": [";
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const SkinInput input = skinInputFromPose(graph, evaluatePose(graph, frames[i]));
        SkinMesh skin = buildSkin(input, options);
        // Over an animation alpha changes little: start the next frame's search from here.
        options.alphaHint = skin.alpha;
        if (!output.isEmpty()) {
            QString path = output;
            if (range)
                path.replace(QLatin1String("%04d"),
                             QStringLiteral("%1").arg(
                                 static_cast<long long>(frames[i]), 4, 10, QLatin1Char('0')));
            QString exportError;
            if (!exportMesh(skin.mesh, path, &exportError)) {
                result.exitCode = ExitUsage;
                result.err += "nereid-cli: " + exportError.toUtf8() + "\n";
                return result;
            }
        }
        if (range)
            result.out += i ? ",\n  " : "\n  ";
        appendStats(result.out, skin, range ? &frames[i] : nullptr);
    }
    result.out += range ? "\n]}\n" : "\n";
    return result;
}

} // namespace nereid
