// SIGINT/SIGTERM set a flag; the master checks it, writes its checkpoint with status
// "interrupted" and ends the job. With `cancel_long_phases` (the master) the signal also
// makes long set-up phases throw Cancelled (search/cancel.hpp), so that the master
// notices it within a second whatever it is doing.
#pragma once

namespace thom {

void install_stop_handlers(bool cancel_long_phases = false);
/// The signal that asked us to stop, or 0.
int stop_requested();

}  // namespace thom
