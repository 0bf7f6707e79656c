// Module isolation probe (test/CMakeLists.txt, tests isolation.*): compiled with the include
// directories of one module, it includes a header that module must not see. The test passes when
// the compiler cannot find that header. The first include checks that the module's own headers
// are found with the same flags, so the probe fails for the right reason only.
#include PROBE_OWN_HEADER
#include PROBE_FORBIDDEN_HEADER
