#pragma once

#include <cstddef>

namespace nereid {

// The skin's worker threads, for the loops of parallel.h: skinThreads() - 1 of them, started at
// the first job and kept. After a job an idle worker keeps looking for the next one for a few
// milliseconds before it sleeps, since a thread started for a job, or woken from sleep, began its
// share up to 0.6 ms late on the virtual machines the skin is built on: longer than many of the
// pipeline's loops take (twenty of them started a thread in each build of the octopus).
//
// Runs call(context, task, worker) once for every task in [0, count), handing the tasks out one
// by one: to the calling thread as worker 0, and to idle workers as 1, 2, ... below
// `participants`. Returns when every task is done. Safe to call from several threads at once and
// from inside a task; a job that finds no worker idle runs on the calling thread, and a caller
// waiting for its workers' last tasks helps with the other jobs meanwhile.
void runOnWorkers(std::size_t count,
                  int participants,
                  void (*call)(void *context, std::size_t task, int worker),
                  void *context);

} // namespace nereid
