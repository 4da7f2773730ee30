/* test_abs_defensive.c -- the debug form of NEVER()/ALWAYS()
 * (abs_defensive.h): the impossible outcome aborts, the possible one keeps
 * the condition's value, as in the release build. */
/* the debug form whatever the build (the coverage builds define SKIDPROOF_COVERAGE) */
#undef SKIDPROOF_COVERAGE
#define SKIDPROOF_DEBUG 1
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "abs_defensive.h"

/* Status of a child that evaluates NEVER(v) (never_not_always 1) or ALWAYS(v). */
static int child_status(int never_not_always, int v)
{
    const pid_t pid = fork();
    if (pid == 0) {
        const int r = never_not_always ? NEVER(v) : ALWAYS(v);
        _exit(r);
    }
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    return status;
}

static void test_debug_build_aborts_on_the_impossible(void **state)
{
    (void)state;
    const int never = child_status(1, 1);
    assert_true(WIFSIGNALED(never) && WTERMSIG(never) == SIGABRT);
    const int always = child_status(0, 0);
    assert_true(WIFSIGNALED(always) && WTERMSIG(always) == SIGABRT);
}

static void test_debug_build_keeps_the_value_otherwise(void **state)
{
    (void)state;
    const int never = child_status(1, 0);
    assert_true(WIFEXITED(never) && WEXITSTATUS(never) == 0);
    const int always = child_status(0, 1);
    assert_true(WIFEXITED(always) && WEXITSTATUS(always) == 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_debug_build_aborts_on_the_impossible),
        cmocka_unit_test(test_debug_build_keeps_the_value_otherwise),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
