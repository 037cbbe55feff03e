#pragma once
// Shared by the fuzz targets. The contract every reader is held to: it returns a valid object or
// throws poroheart::InputError. Any other exception aborts here (libFuzzer then reports a
// crash and saves the input); crashes, sanitizer reports, hangs and leaks are caught by
// libFuzzer / ASan / UBSan themselves.
#include <cxxabi.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/errors.hpp"

// Leaks inside VTK (its XML reader leaks a few objects on some malformed files) are not the
// readers' to fix: LeakSanitizer ignores allocations made from libvtk*. Leaks from poroheart's
// code are still reported. (Defined here, not inline: every fuzz target has exactly one source
// file including this.)
extern "C" const char* __lsan_default_suppressions() { return "leak:libvtk\n"; }
// A request for more memory than there is returns null / throws std::bad_alloc, as without ASan
// (a corrupt count in a file must give an InputError, not an abort). Memory a reader really
// uses is bounded by libFuzzer's -rss_limit_mb (tools/fuzz.sh).
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

namespace poroheart::fuzz {

// A file holding the input, named by the process id and `suffix` (the readers go by the
// extension), in the first writable of $TMPDIR, /dev/shm (no disk traffic) and /tmp. Reused by
// every run of the process.
inline const std::string& input_path(const char* suffix) {
  static const std::string path = [suffix] {
    std::vector<std::string> dirs;
    if (const char* t = std::getenv("TMPDIR"); t && *t) dirs.push_back(t);
    dirs.push_back("/dev/shm");
    dirs.push_back("/tmp");
    for (const auto& d : dirs) {
      const std::string p = (std::filesystem::path(d) / ("poroheart_fuzz_" + std::to_string(getpid()) + suffix)).string();
      if (std::ofstream(p, std::ios::binary)) return p;
    }
    std::fprintf(stderr, "fuzz harness: no writable temporary directory\n");
    std::abort();
  }();
  return path;
}

inline const std::string& write_input(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string& path = input_path(suffix);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

// Removes the input file when the process exits normally.
struct RemoveOnExit {
  std::string path;
  ~RemoveOnExit() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

[[noreturn]] inline void bug(const std::string& what) {
  std::fprintf(stderr, "\n*** poroheart fuzz: contract violated: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// POROHEART_FUZZ_VERBOSE=1: print what each step gave (to see what a seed or a crash input
// exercises: run the target on the file, e.g. build/fuzz/fuzz_gmsh FILE).
inline bool verbose() {
  static const bool v = [] {
    const char* e = std::getenv("POROHEART_FUZZ_VERBOSE");
    return e && *e && std::string(e) != "0";
  }();
  return v;
}

// Runs `f`; an InputError is the accepted way to refuse an input (its message must not be
// empty), anything else is a bug.
template <class F>
void expect_ok_or_input_error(F&& f, const char* what = nullptr) {
  try {
    f();
    if (verbose() && what) std::fprintf(stderr, "%s: ok\n", what);
  } catch (const InputError& e) {
    if (std::string(e.what()).empty()) bug("InputError with an empty message");
    if (verbose() && what) std::fprintf(stderr, "%s: InputError: %s\n", what, e.what());
  } catch (const std::exception& e) {
    int status = 0;
    char* name = abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status);
    bug(std::string("exception other than InputError: ") + (name ? name : typeid(e).name()) + ": " + e.what());
  } catch (...) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    int status = 0;
    char* name = t ? abi::__cxa_demangle(t->name(), nullptr, nullptr, &status) : nullptr;
    bug(std::string("non-std exception of type ") + (name ? name : t ? t->name() : "?"));
  }
}

#define PH_FUZZ_CHECK(cond, what) \
  do {                            \
    if (!(cond)) ::poroheart::fuzz::bug(std::string(what) + " (" #cond ")"); \
  } while (0)

}  // namespace poroheart::fuzz
