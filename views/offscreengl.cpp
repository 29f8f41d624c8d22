#include "views/offscreengl.h"

#include <QSurfaceFormat>

namespace nereid {

bool OffscreenGL::create(int depthBufferSize)
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    if (depthBufferSize > 0)
        format.setDepthBufferSize(depthBufferSize);
    m_surface.setFormat(format);
    m_surface.create();
    m_context.setFormat(format);
    return m_surface.isValid() && m_context.create() && makeCurrent();
}

} // namespace nereid
