// Kept apart: <asm/termbits.h> (termios2) cannot be included together with <termios.h>.
#include "app/lms_sim/pty_speed.h"

#include <asm/termbits.h>
#include <sys/ioctl.h>

namespace parkmap::lms_sim {

int tty_speed_baud(int fd) {
  struct termios2 t {};
  if (ioctl(fd, TCGETS2, &t) != 0) return 0;
  return static_cast<int>(t.c_ospeed);
}

bool set_tty_speed_baud(int fd, int baud) {
  struct termios2 t {};
  if (ioctl(fd, TCGETS2, &t) != 0) return false;
  t.c_cflag &= ~static_cast<tcflag_t>(CBAUD);
  t.c_cflag |= BOTHER;
  t.c_ispeed = static_cast<speed_t>(baud);
  t.c_ospeed = static_cast<speed_t>(baud);
  return ioctl(fd, TCSETS2, &t) == 0;
}

}  // namespace parkmap::lms_sim
