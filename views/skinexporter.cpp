#include "views/skinexporter.h"

#include "skin/buildskin.h"
#include "skin/meshexport.h"

#include <QDir>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>

namespace nereid {

SkinExporter::SkinExporter(QObject *parent)
    : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, [this] {
        const Outcome outcome = m_watcher.result();
        m_busy = false;
        emit finished(outcome.ok, outcome.message);
    });
}

SkinExporter::~SkinExporter()
{
    cancel();
    m_watcher.waitForFinished();
}

bool SkinExporter::isSupportedPath(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == u"obj" || suffix == u"ply" || suffix == u"stl" || suffix == u"off";
}

QString SkinExporter::fileFilter()
{
    return tr("Wavefront OBJ (*.obj);;Stanford PLY (*.ply);;STL (*.stl);;OFF (*.off)");
}

bool SkinExporter::start(SkinInput input, SkinOptions options, const QString &path)
{
    if (isRunning())
        return false;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_busy = true;
    m_watcher.setFuture(QtConcurrent::run(
        [input = std::move(input), options, path, cancel = m_cancel]() -> Outcome {
            const SkinMesh skin = buildSkin(input, options, cancel.get());
            const QString name = QDir::toNativeSeparators(path);
            if (skin.cancelled || cancel->load())
                return {false, true, tr("Skin export cancelled: nothing written")};
            QString error;
            if (!exportMesh(skin.mesh, path, &error))
                return {false, false, tr("Could not export the skin to %1: %2").arg(name, error)};
            return {true,
                    false,
                    tr("Exported the skin to %1 (%2 vertices, %3 faces%4)")
                        .arg(name)
                        .arg(skin.mesh.n_vertices())
                        .arg(skin.mesh.n_faces())
                        .arg(skin.watertight ? QString() : tr(", NOT watertight"))};
        }));
    return true;
}

void SkinExporter::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

} // namespace nereid
