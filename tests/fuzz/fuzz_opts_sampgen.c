/* Fuzzes sampgen's option parser and its error paths. */
#define TOOL_MAIN sampgen_main
#include "opts_harness.h"
#define main sampgen_main
#include "../../tools/sampgen.c"
