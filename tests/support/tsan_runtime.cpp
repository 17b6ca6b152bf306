// Linked into the test executables of the ThreadSanitizer build (SWELL_TSAN),
// with LLVM's Archer (libarcher.so), so that they run correctly as they are,
// from ctest or by hand, without an environment to set.
//
// libomp is not instrumented: its own memory accesses are left unchecked
// (Archer tells TSan what its barriers, reductions and locks mean), and a
// report stops the program with TSan's exit code, failing the test.
extern "C" const char* __tsan_default_options() {
    return "ignore_noninstrumented_modules=1:halt_on_error=1";
}
