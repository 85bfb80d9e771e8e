#include "navion/kernel_exit.h"

// A kernel's C sources are compiled with -fexceptions (navion_add_hls_kernel),
// so the exception unwinds through them to the caller of the top.
extern "C" {
void navion_kernel_exit(int status) { throw navion::kernel_exit(status, false); }
void navion_kernel__Exit(int status) { throw navion::kernel_exit(status, false); }
void navion_kernel_quick_exit(int status) { throw navion::kernel_exit(status, false); }
void navion_kernel_abort(void) { throw navion::kernel_exit(0, true); }
}
