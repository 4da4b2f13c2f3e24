/* SPDX-License-Identifier: MIT */
/* Programs the harness must fail (tests/harness/selftest.sh): argv[1] "empty" runs a
 * test function that checks nothing, "none" runs no test, "one" one passing check. */
#include <string.h>

#include "lf_test.h"

static void checks_nothing(void) {}

static void checks_once(void)
{
    LF_CHECK(1 + 1 == 2);
}

int main(int argc, char **argv)
{
    const char *mode = argc > 1 ? argv[1] : "";
    if (strcmp(mode, "empty") == 0) {
        LF_RUN(checks_once);
        LF_RUN(checks_nothing);
    } else if (strcmp(mode, "one") == 0) {
        LF_RUN(checks_once);
    }
    LF_TEST_MAIN_END();
}
