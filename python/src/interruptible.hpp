// Running core work with the GIL released, Ctrl-C reaching the core's cancel
// flag: the work runs on this thread or a worker while the calling thread
// checks Python's signals now and then (PyErr_CheckSignals, the GIL taken back
// briefly); a KeyboardInterrupt sets the flag, the core stops and throws
// rotavg::Cancelled, and the interrupt is raised in Python.
#pragma once

#include <atomic>
#include <functional>

namespace rotavg::python {

// Calls work(cancel), the GIL released. Large work (`watched`) runs on a
// worker thread while this one checks the signals every 20 ms; small work
// runs here and checks them from `checkpoint`, which the work calls now and
// then (progress callbacks) and which takes the GIL only every 20 ms. Raises
// the pending Python exception (KeyboardInterrupt) after the work stopped.
void run_interruptible(bool watched,
                       const std::function<void(const std::atomic<bool>& cancel,
                                                const std::function<void()>& checkpoint)>& work);

}  // namespace rotavg::python
