#pragma once

#include "skin/skininput.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>

namespace nereid {

/// Builds the skin of a pose snapshot on a worker thread and writes it to a mesh file (.obj,
/// .ply, .stl, .off, by the suffix). start() returns at once; finished() reports in the caller's
/// thread. cancel() stops the build between two of its steps.
class SkinExporter : public QObject
{
    Q_OBJECT

public:
    explicit SkinExporter(QObject *parent = nullptr);
    ~SkinExporter() override;

    /// Whether \a path names one of the formats meshexport.h writes.
    static bool isSupportedPath(const QString &path);
    /// The file dialog's filter for those formats.
    static QString fileFilter();

    /// False when an export is already running.
    bool start(SkinInput input, SkinOptions options, const QString &path);
    void cancel();
    /// From start() until finished() has been emitted (not only while the worker runs), so a
    /// second export is refused until the first one's outcome has been reported.
    bool isRunning() const { return m_busy; }

signals:
    /// \a message names the file and the mesh, or says why nothing was written.
    void finished(bool ok, const QString &message);

private:
    struct Outcome
    {
        bool ok = false;
        bool cancelled = false;
        QString message;
    };

    QFutureWatcher<Outcome> m_watcher;
    bool m_busy = false;
    std::shared_ptr<std::atomic<bool>> m_cancel;
};

} // namespace nereid
