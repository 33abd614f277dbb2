#pragma once
// The line speed a tty is set to, in baud, read with TCGETS2 (the kernel's own number, so
// custom rates set with BOTHER are seen too). On a pseudo-terminal the master reads the speed
// the slave's user set: that is how the simulated device learns the host's baud rate.
namespace parkmap::lms_sim {

// Returns 0 when the speed cannot be read.
int tty_speed_baud(int fd);
// Sets both speeds of a real tty to `baud` (termios2 BOTHER); false on failure.
bool set_tty_speed_baud(int fd, int baud);

}  // namespace parkmap::lms_sim
