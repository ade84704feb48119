// LeakSanitizer suppressions built into the executables that import meshes
// (climbcover, the mesh fuzzer, the fuzz replay test), for sanitizer builds
// only; other builds never call this hook.
//
// assimp 5.2 (Debian's libassimp5) leaks the mesh it was building when its
// OBJ reader gives up on a face with an index out of range (found by
// fuzz_mesh_import, input in tests/fuzz/regressions/mesh_import/). The
// importer has already failed and climbcover refuses the file with exit 2;
// the leak is a few hundred bytes per failed import inside a library we do
// not build, so it is suppressed by library name, not fixed here. Leaks in
// climbcover's own code are still reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\n"; }

// LeakSanitizer prints a table of the suppressions it used at exit; that
// would break the contract of one line on stderr for bad input (and the
// tests that check it) whenever an assimp leak was suppressed. The
// environment's LSAN_OPTIONS still override this.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
