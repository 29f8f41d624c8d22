// OpenMesh registers its readers and writers in MeshIO.hh, which must come before the kernel.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "skin/meshexport.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {

// OpenMesh's writers log their progress ("[OBJWriter] : write file") to omlog and their failures
// ("[OBJWriter] : cannot open file") to omerr, which reach the terminal of `nereid-cli skin`
// beside its own messages (a failure's own message says what to do): quiet while writing.
class QuietOpenMeshStream
{
public:
    explicit QuietOpenMeshStream(OpenMesh::mostream &stream)
        : m_stream(stream)
        , m_wasEnabled(stream.is_enabled())
    {
        m_stream.disable();
    }
    ~QuietOpenMeshStream()
    {
        if (m_wasEnabled)
            m_stream.enable();
    }
    QuietOpenMeshStream(const QuietOpenMeshStream &) = delete;
    QuietOpenMeshStream &operator=(const QuietOpenMeshStream &) = delete;

private:
    OpenMesh::mostream &m_stream;
    bool m_wasEnabled;
};

// The digits OpenMesh's text writers print. They round the points to floats and print 6 digits
// by default: the OFF writer 6 significant ones, which moved the octopus's vertices by up to
// 5e-6; the OBJ writer 6 decimals, which left a creature a hundredth of a unit long 3 digits.
// 9 significant digits give each float back exactly; OBJ's decimals are counted from the mesh's
// size.
std::streamsize textDigits(const SkinTriMesh &mesh, const QString &suffix)
{
    constexpr int kFloatDigits = std::numeric_limits<float>::max_digits10;
    if (suffix != QLatin1String("obj"))
        return kFloatDigits;
    double size = 0;
    for (const auto v : mesh.vertices())
        size = std::max(size, mesh.point(v).max_abs());
    if (!(size > 0) || !std::isfinite(size))
        return kFloatDigits;
    const int integerDigits = int(std::floor(std::log10(size))) + 1;
    return std::clamp(kFloatDigits - integerDigits, 6, 30);
}

} // namespace

bool exportMesh(const SkinTriMesh &mesh, const QString &path, QString *error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    OpenMesh::IO::Options options = OpenMesh::IO::Options::Default;
    if (suffix == QLatin1String("stl") || suffix == QLatin1String("ply"))
        options += OpenMesh::IO::Options::Binary;
    else if (suffix != QLatin1String("obj") && suffix != QLatin1String("off")) {
        if (error)
            *error = QStringLiteral("Cannot write '%1': unknown mesh format '.%2'; use .obj, "
                                    ".ply, .stl or .off.")
                         .arg(path, suffix);
        return false;
    }
    const QFileInfo info(path);
    if (!info.absoluteDir().exists()) {
        if (error)
            *error = QStringLiteral("Cannot write '%1': the folder '%2' does not exist; create it "
                                    "or choose another path.")
                         .arg(path, info.absolutePath());
        return false;
    }
    if (info.isDir()) {
        if (error)
            *error = QStringLiteral("Cannot write '%1': it is a folder; choose a file name "
                                    "inside it.")
                         .arg(path);
        return false;
    }
    if (info.exists() ? !info.isWritable() : !QFileInfo(info.absolutePath()).isWritable()) {
        if (error)
            *error = QStringLiteral("Cannot write '%1': permission denied; choose a folder you "
                                    "can write to.")
                         .arg(path);
        return false;
    }
    try {
        const QuietOpenMeshStream quietLog(omlog());
        const QuietOpenMeshStream quietErrors(omerr());
        if (OpenMesh::IO::write_mesh(mesh, path.toStdString(), options, textDigits(mesh, suffix)))
            return true;
    } catch (const std::exception &e) {
        if (error)
            *error
                = QStringLiteral("Cannot write '%1': %2.").arg(path, QString::fromUtf8(e.what()));
        return false;
    }
    if (error)
        *error = QStringLiteral("Cannot write '%1': check that the file is writable and that "
                                "the disk is not full.")
                     .arg(path);
    return false;
}

} // namespace nereid
