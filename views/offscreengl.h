#pragma once

#include <QOffscreenSurface>
#include <QOpenGLContext>

namespace nereid {

/// An OpenGL 3.3 core context on an offscreen surface, for drawing without a window (the
/// command line's renders, benchmarks) or for asking what the OpenGL implementation is.
class OffscreenGL
{
public:
    /// Creates the surface and the context and makes the context current; false (and nothing
    /// current) if this display cannot give OpenGL 3.3 core.
    bool create(int depthBufferSize = 0);
    bool makeCurrent() { return m_context.makeCurrent(&m_surface); }
    void doneCurrent() { m_context.doneCurrent(); }
    QOpenGLContext &context() { return m_context; }

private:
    // Declared in this order so the context goes before its surface.
    QOffscreenSurface m_surface;
    QOpenGLContext m_context;
};

} // namespace nereid
