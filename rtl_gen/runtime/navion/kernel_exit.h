// The end of a kernel through exit(status), _Exit, quick_exit or abort():
// both builds of a kernel throw navion::kernel_exit from the call instead of
// ending the program. The native <n>_csim is compiled with exit, _Exit,
// quick_exit and abort renamed to the navion_kernel_* functions below
// (navion_add_hls_kernel); rtl::<top>(...) throws it when the module's
// exit_kind port says the call ended that way (exit_status holds the status).
#pragma once

#include <stdexcept>
#include <string>

namespace navion {

class kernel_exit : public std::runtime_error {
 public:
  kernel_exit(int status, bool aborted)
      : std::runtime_error(aborted ? std::string("the kernel called abort()")
                                   : "the kernel called exit(" + std::to_string(status) + ")"),
        status_(status),
        aborted_(aborted) {}
  // The status given to exit (0 after abort()).
  int status() const { return status_; }
  // true: abort(); false: exit, _Exit or quick_exit.
  bool aborted() const { return aborted_; }

 private:
  int status_;
  bool aborted_;
};

}  // namespace navion

extern "C" {
[[noreturn]] void navion_kernel_exit(int status);
[[noreturn]] void navion_kernel__Exit(int status);
[[noreturn]] void navion_kernel_quick_exit(int status);
[[noreturn]] void navion_kernel_abort(void);
}
