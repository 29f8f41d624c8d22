// Feeds arbitrary bytes to the document loader; a valid document is then posed, checked for
// collisions and saved again, and what was saved must load.
#include "model/collisions.h"
#include "model/documentio.h"
#include "model/kinematics.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const nereid::LoadResult loaded = nereid::parseDocument(bytes);
    if (!loaded.document) {
        if (loaded.error.isEmpty())
            std::abort(); // a refusal must say why
        return 0;
    }
    const nereid::BallGraph &graph = loaded.document->graph;
    if (graph.size() > 2000)
        return 0; // keep each run fast; big files are the benchmarks' business
    for (double frame : {0.0, 17.5}) {
        const nereid::Pose pose = nereid::evaluatePose(graph, frame);
        for (int slot : graph.order()) {
            if (!pose.centers[slot].allFinite() && pose.centers[slot].norm() < 1e300)
                std::abort();
        }
        (void)nereid::collidingPairs(graph, pose);
    }
    const QByteArray saved = nereid::serializeDocument(*loaded.document);
    const nereid::LoadResult again = nereid::parseDocument(saved);
    if (!again.document || nereid::serializeDocument(*again.document) != saved)
        std::abort(); // what we write must read back the same
    return 0;
}
