// SIGINT/SIGTERM set a flag; the master checks it, writes its checkpoint with status
// "interrupted" and ends the job.
#pragma once

namespace thom {

void install_stop_handlers();
/// The signal that asked us to stop, or 0.
int stop_requested();

}  // namespace thom
