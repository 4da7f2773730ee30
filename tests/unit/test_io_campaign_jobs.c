/*
 * test_io_campaign_jobs.c -- `skidproof campaign -j N` and its --out
 * directory, end to end (build/skidproof, run from the repository root):
 *  - -j 2 (and more workers than runs) gives the same bytes as -j 1: the
 *    stdout tables, campaign.csv, manifest.tsv, every scenario folder and
 *    the exit status;
 *  - a campaign on a directory another process has locked exits 3 at once,
 *    naming the directory;
 *  - stale out_set temporaries are removed, other files kept;
 *  - --resume reruns nothing that is complete and unchanged, reruns what
 *    changed or lost a file, and writes the same campaign.csv;
 *  - SIGINT after the first run leaves a manifest listing only complete
 *    runs, no temporaries and no campaign.csv, and exits 130; --resume
 *    then completes the campaign with the bytes of an uninterrupted one;
 *  - a worker that dies costs only its run (SIM-FAIL, status 1);
 *  - the progress line is drawn in place when stderr is a terminal;
 *  - bad options, a malformed manifest and an unremovable old
 *    campaign.csv are refused.
 */
/* posix_openpt, grantpt, unlockpt, ptsname (the tty progress test). */
#define _XOPEN_SOURCE 700

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "out_guard.h"
#include "sha256.h"
#include "test_files.h"

/* Short landings of the default campaign, in sorted order. */
static const char *const g_scen[] = {"scenarios/dry_off.ini", "scenarios/dry_on.ini",
                                     "scenarios/wet_off.ini", "scenarios/wet_on.ini"};
#define N_SCEN 4

/* campaign <scenarios> --out out [extra...]; stdout to table. */
static int campaign(const char *out, const char *table, const char *const *extra, char **err)
{
    const char *args[24];
    size_t n = 0;
    args[n++] = "campaign";
    for (size_t i = 0; i < N_SCEN; i++) {
        args[n++] = g_scen[i];
    }
    args[n++] = "--out";
    args[n++] = out;
    for (size_t i = 0; extra != NULL && extra[i] != NULL && n < 23; i++) {
        args[n++] = extra[i];
    }
    args[n] = NULL;
    return test_run_cli(args, table, err);
}

static void assert_same_file(const char *a, const char *b)
{
    char *x = test_read_file(a);
    char *y = test_read_file(b);
    if (x == NULL || y == NULL || strcmp(x, y) != 0) {
        fail_msg("%s and %s differ (or are missing)", a, b);
    }
    free(x);
    free(y);
}

/* Every file under a has the same bytes under b, and the entry counts
 * match (one level of folders: the campaign layout). */
static void assert_same_tree(const char *a, const char *b)
{
    assert_int_equal(test_count_entries(a), test_count_entries(b));
    DIR *d = opendir(a);
    assert_non_null(d);
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
            continue;
        }
        char pa[TEST_PATH_MAX];
        char pb[TEST_PATH_MAX];
        test_join_path(pa, sizeof pa, a, e->d_name);
        test_join_path(pb, sizeof pb, b, e->d_name);
        struct stat st;
        assert_int_equal(stat(pa, &st), 0);
        if (S_ISDIR(st.st_mode)) {
            assert_same_tree(pa, pb);
        } else {
            assert_same_file(pa, pb);
        }
    }
    (void)closedir(d);
}

/* Number of out_set temporaries under dir (one level of folders). */
static int count_temporaries(const char *dir)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        return 0;
    }
    int count = 0;
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        char p[TEST_PATH_MAX];
        struct stat st;
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
            continue;
        }
        count += out_is_temporary(e->d_name);
        test_join_path(p, sizeof p, dir, e->d_name);
        if (stat(p, &st) == 0 && S_ISDIR(st.st_mode)) {
            count += count_temporaries(p);
        }
    }
    (void)closedir(d);
    return count;
}

static ino_t inode_of(const char *dir, const char *rel)
{
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, dir, rel);
    struct stat st;
    return stat(p, &st) == 0 ? st.st_ino : 0;
}

/* Rows of manifest text with the given status column ("\tok\t"). */
static int count_rows(const char *manifest, const char *status_col)
{
    int n = 0;
    for (const char *p = manifest; (p = strstr(p, status_col)) != NULL; p++) {
        n++;
    }
    return n;
}

static char g_ref[TEST_PATH_MAX];       /* the -j 1 campaign */
static char g_ref_table[TEST_PATH_MAX]; /* its stdout */

static int setup(void **state)
{
    if (test_scratch_setup(state) != 0) {
        return -1;
    }
    test_join_path(g_ref, sizeof g_ref, test_scratch_dir, "ref");
    test_join_path(g_ref_table, sizeof g_ref_table, test_scratch_dir, "ref.txt");
    const char *j1[] = {"-j", "1", NULL};
    return campaign(g_ref, g_ref_table, j1, NULL) == 0 ? 0 : -1;
}

static void test_parallel_equals_serial_byte_for_byte(void **state)
{
    (void)state;
    const char *const workers[] = {"2", "7"};
    for (size_t k = 0; k < 2; k++) {
        char out[TEST_PATH_MAX];
        char table[TEST_PATH_MAX];
        char name[32];
        (void)snprintf(name, sizeof name, "par%s", workers[k]);
        test_join_path(out, sizeof out, test_scratch_dir, name);
        (void)snprintf(name, sizeof name, "par%s.txt", workers[k]);
        test_join_path(table, sizeof table, test_scratch_dir, name);
        const char *extra[] = {"-j", workers[k], NULL};
        assert_int_equal(campaign(out, table, extra, NULL), 0);
        assert_same_file(table, g_ref_table);
        assert_same_tree(out, g_ref);
    }
    /* The reference has what the layout promises. */
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, g_ref, "manifest.tsv");
    char *m = test_read_file(p);
    assert_non_null(m);
    assert_int_equal(count_rows(m, "\tok\ttrace.csv,summary.json\n"), N_SCEN);
    free(m);
    assert_int_equal(test_count_entries(g_ref), N_SCEN + 3); /* + csv, manifest, lock */
}

static void test_failed_run_same_status_in_parallel(void **state)
{
    (void)state;
    char bad[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "bottom_off.ini",
                                     "[scenario]\nabs_unit = off\n[touchdown]\nsink_rate_mps = 4\n"
                                     "[main_strut]\nspring_force_scale_n = 1000\n"
                                     "damping_quad_ns2pm2 = 0\ndamping_linear_nspm = 0\n",
                                     bad, sizeof bad), 0);
    char out1[TEST_PATH_MAX];
    char out2[TEST_PATH_MAX];
    char t1[TEST_PATH_MAX];
    char t2[TEST_PATH_MAX];
    test_join_path(out1, sizeof out1, test_scratch_dir, "fail1");
    test_join_path(out2, sizeof out2, test_scratch_dir, "fail2");
    test_join_path(t1, sizeof t1, test_scratch_dir, "fail1.txt");
    test_join_path(t2, sizeof t2, test_scratch_dir, "fail2.txt");
    const char *a1[] = {"campaign", bad, "scenarios/dry_on.ini", "-j", "1", "--out", out1, NULL};
    const char *a2[] = {"campaign", bad, "scenarios/dry_on.ini", "-j2", "--out", out2, NULL};
    assert_int_equal(test_run_cli(a1, t1, NULL), 1);
    assert_int_equal(test_run_cli(a2, t2, NULL), 1);
    assert_same_file(t1, t2);
    assert_same_tree(out1, out2);
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out2, "manifest.tsv");
    char *m = test_read_file(p);
    assert_non_null(m);
    assert_non_null(strstr(m, "\nbottom_off\t"));
    assert_int_equal(count_rows(m, "\tfailed\t-\n"), 1);
    free(m);
}

/* Fields of one CSV line, quotes honoured (RFC 4180). */
static int csv_fields(const char *line)
{
    int n = 1;
    int quoted = 0;
    for (const char *c = line; *c != '\0' && *c != '\n'; c++) {
        if (*c == '"') {
            quoted = !quoted;
        } else if (*c == ',' && !quoted) {
            n++;
        }
    }
    return n;
}

/* A run that violates two monitors: its status lists both, quoted, so that
 * campaign.csv keeps one field per column (the valve stuck open from 0.5 s
 * on wet violates SYS-05 and SYS-06, spec/fmea.md FM-25). */
static void test_status_with_two_violations_is_one_csv_field(void **state)
{
    (void)state;
    char *base = test_read_file("scenarios/wet_on.ini");
    assert_non_null(base);
    char text[8192];
    int len = snprintf(text, sizeof text, "%s\n[faults]\nvalve_open_time_s = 0.5\n", base);
    free(base);
    assert_true(len > 0 && (size_t)len < sizeof text);
    char scen[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "valve_open_on.ini", text, scen, sizeof scen), 0);
    char out[TEST_PATH_MAX];
    char table[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "twoviol");
    test_join_path(table, sizeof table, test_scratch_dir, "twoviol.txt");
    const char *args[] = {"campaign", scen, "--out", out, NULL};
    (void)test_run_cli(args, table, NULL);
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out, "campaign.csv");
    char *csv = test_read_file(p);
    assert_non_null(csv);
    const char *row = strchr(csv, '\n');
    assert_non_null(row);
    row++;
    assert_non_null(strstr(row, ",\"SYS-05,SYS-06\","));
    assert_int_equal(csv_fields(row), csv_fields(csv));
    free(csv);
}

static void test_locked_directory_exits_3(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char err_buf[512];
    test_join_path(out, sizeof out, test_scratch_dir, "locked");
    assert_int_equal(mkdir(out, 0777), 0);
    int fd = -1;
    assert_int_equal(out_dir_lock(out, &fd, err_buf, sizeof err_buf), 0);
    char *err = NULL;
    int rc = campaign(out, NULL, NULL, &err);
    out_dir_unlock(fd);
    if (rc != 3 || err == NULL || strstr(err, out) == NULL
        || strstr(err, "in use by another campaign") == NULL) {
        fail_msg("status %d, stderr: %s", rc, err != NULL ? err : "(none)");
    }
    free(err);
    assert_int_equal(test_count_entries(out), 1); /* only the lock file: nothing written */
}

static void test_stale_temporaries_are_removed(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char sub[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "stale");
    test_join_path(sub, sizeof sub, out, "dry_on");
    assert_int_equal(mkdir(out, 0777), 0);
    assert_int_equal(mkdir(sub, 0777), 0);
    assert_int_equal(test_write_file(sub, ".trace.csv.tmpAbC123", "half a trace", NULL, 0), 0);
    assert_int_equal(test_write_file(out, ".campaign.csv.tmpQwErTy", "half", NULL, 0), 0);
    assert_int_equal(test_write_file(out, "notes.txt", "keep me", NULL, 0), 0);
    char *err = NULL;
    const char *extra[] = {"-j", "2", NULL};
    assert_int_equal(campaign(out, NULL, extra, &err), 0);
    assert_non_null(err);
    assert_non_null(strstr(err, "removed 2 stale temporary files"));
    free(err);
    assert_int_equal(count_temporaries(out), 0);
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out, "notes.txt");
    assert_true(test_exists(p));
    test_join_path(p, sizeof p, out, "campaign.csv");
    char ref_csv[TEST_PATH_MAX];
    test_join_path(ref_csv, sizeof ref_csv, g_ref, "campaign.csv");
    assert_same_file(p, ref_csv);
}

static void test_resume_skips_complete_runs(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char table[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "resume");
    test_join_path(table, sizeof table, test_scratch_dir, "resume.txt");
    assert_int_equal(campaign(out, NULL, NULL, NULL), 0);
    ino_t before[N_SCEN];
    const char *traces[N_SCEN] = {"dry_off/trace.csv", "dry_on/trace.csv", "wet_off/trace.csv",
                                  "wet_on/trace.csv"};
    for (size_t i = 0; i < N_SCEN; i++) {
        before[i] = inode_of(out, traces[i]);
        assert_true(before[i] != 0);
    }
    /* A renamed-into-place trace has a new inode: equal inodes = skipped. */
    const char *resume[] = {"--resume", NULL};
    assert_int_equal(campaign(out, table, resume, NULL), 0);
    for (size_t i = 0; i < N_SCEN; i++) {
        assert_true(inode_of(out, traces[i]) == before[i]);
    }
    assert_same_file(table, g_ref_table);
    assert_same_tree(out, g_ref);

    /* A lost output and a campaign without --resume rerun. */
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out, "wet_on/trace.csv");
    assert_int_equal(unlink(p), 0);
    const char *resume_progress[] = {"--resume", "--progress", NULL};
    char *err = NULL;
    assert_int_equal(campaign(out, table, resume_progress, &err), 0);
    assert_non_null(err);
    assert_non_null(strstr(err, "campaign: 1/1 done (3 skipped), 0 failed, "));
    free(err);
    assert_true(inode_of(out, traces[0]) == before[0]);
    assert_true(inode_of(out, traces[3]) != 0);
    assert_same_tree(out, g_ref);
    assert_int_equal(campaign(out, NULL, NULL, NULL), 0);
    assert_true(inode_of(out, traces[0]) != before[0]);
}

static void test_resume_reruns_a_changed_scenario(void **state)
{
    (void)state;
    char sdir[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    test_join_path(sdir, sizeof sdir, test_scratch_dir, "changing");
    test_join_path(out, sizeof out, test_scratch_dir, "changing_out");
    assert_int_equal(mkdir(sdir, 0777), 0);
    const char *ini = "[scenario]\nabs_unit = off\n[runway]\nmu_max = 0.6\n";
    assert_int_equal(test_write_file(sdir, "a_off.ini", ini, NULL, 0), 0);
    assert_int_equal(test_write_file(sdir, "b_off.ini", ini, NULL, 0), 0);
    const char *args[] = {"campaign", sdir, "--out", out, "--resume", NULL};
    assert_int_equal(test_run_cli(args, NULL, NULL), 0); /* no manifest yet: runs all */
    ino_t a = inode_of(out, "a_off/trace.csv");
    ino_t b = inode_of(out, "b_off/trace.csv");
    /* Same result, other bytes: the hash, not the outcome, decides. */
    assert_int_equal(test_write_file(sdir, "b_off.ini", "; edited\n[scenario]\nabs_unit = off\n"
                                                        "[runway]\nmu_max = 0.6\n", NULL, 0), 0);
    assert_int_equal(test_run_cli(args, NULL, NULL), 0);
    assert_true(inode_of(out, "a_off/trace.csv") == a);
    assert_true(inode_of(out, "b_off/trace.csv") != b);
}

/* Start the binary with args; stdout and stderr to files. */
static pid_t spawn_cli(const char *const *args, const char *out_path, const char *err_path)
{
    pid_t pid = fork();
    if (pid == 0) {
        int o = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int e = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) {
            _exit(126);
        }
        const char *bin = test_cli_binary();
        char *argv[32];
        size_t n = 0;
        argv[n++] = (char *)bin;
        for (size_t i = 0; args[i] != NULL && n < 31; i++) {
            argv[n++] = (char *)args[i];
        }
        argv[n] = NULL;
        execv(bin, argv);
        _exit(127);
    }
    return pid;
}

static void test_sigint_leaves_only_complete_runs(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char so[TEST_PATH_MAX];
    char se[TEST_PATH_MAX];
    char mpath[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "interrupted");
    test_join_path(so, sizeof so, test_scratch_dir, "int_out.txt");
    test_join_path(se, sizeof se, test_scratch_dir, "int_err.txt");
    test_join_path(mpath, sizeof mpath, out, "manifest.tsv");
    /* The short dry run first, then the long snowy ones: most are still
     * to come when the first one completes. */
    const char *args[] = {"campaign", "scenarios/dry_on.ini", "scenarios/snow_off.ini",
                          "scenarios/snow_on.ini", "scenarios/snow_ideal.ini",
                          "scenarios/wetspeed_off.ini", "scenarios/wetspeed_on.ini",
                          "--out", out, "-j", "1", NULL};
    pid_t pid = spawn_cli(args, so, se);
    assert_true(pid > 0);
    /* -j 1 runs them in order: once snow_off's trace temporary exists,
     * dry_on is complete and snow_off is half-way (about 50 ms a run). */
    char running[TEST_PATH_MAX];
    test_join_path(running, sizeof running, out, "snow_off");
    for (int tries = 0; tries < 20000 && count_temporaries(running) == 0; tries++) { /* 20 s */
        struct timespec ms = {0, 1000000L};
        (void)nanosleep(&ms, NULL);
    }
    assert_int_equal(kill(pid, SIGINT), 0);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    assert_int_equal(WEXITSTATUS(wstatus), 130);
    char *err = test_read_file(se);
    assert_non_null(err);
    assert_non_null(strstr(err, "campaign stopped by SIGINT"));
    free(err);

    char *m = test_read_file(mpath);
    assert_non_null(m);
    int ok_rows = count_rows(m, "\tok\t");
    int other = count_rows(m, "\tfailed\t");
    int interrupted = count_rows(m, "\tinterrupted\t-\n");
    free(m);
    assert_true(ok_rows >= 1 && ok_rows < 6);
    assert_int_equal(other, 0);
    assert_true(interrupted <= 1); /* -j 1: at most the one running */
    assert_int_equal(count_temporaries(out), 0);
    if (interrupted == 1) { /* snow_off was killed (not just finished): no folder left */
        assert_false(test_exists(running));
    }
    /* Folders are the complete runs; no campaign.csv; manifest, lock. */
    assert_int_equal(test_count_entries(out), ok_rows + 2);
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out, "campaign.csv");
    assert_false(test_exists(p));
    char *table = test_read_file(so);
    assert_non_null(table);
    assert_string_equal(table, ""); /* no table for a stopped campaign */
    free(table);

    /* --resume finishes it; the result is that of an uninterrupted run. */
    char ref[TEST_PATH_MAX];
    char ref_table[TEST_PATH_MAX];
    test_join_path(ref, sizeof ref, test_scratch_dir, "uninterrupted");
    test_join_path(ref_table, sizeof ref_table, test_scratch_dir, "unint.txt");
    const char *resume[] = {"campaign", "scenarios/dry_on.ini", "scenarios/snow_off.ini",
                            "scenarios/snow_on.ini", "scenarios/snow_ideal.ini",
                            "scenarios/wetspeed_off.ini", "scenarios/wetspeed_on.ini",
                            "--out", out, "--resume", NULL};
    assert_int_equal(test_run_cli(resume, so, NULL), 0);
    const char *full[] = {"campaign", "scenarios/dry_on.ini", "scenarios/snow_off.ini",
                          "scenarios/snow_on.ini", "scenarios/snow_ideal.ini",
                          "scenarios/wetspeed_off.ini", "scenarios/wetspeed_on.ini",
                          "--out", ref, NULL};
    assert_int_equal(test_run_cli(full, ref_table, NULL), 0);
    assert_same_file(so, ref_table);
    assert_same_tree(out, ref);
}

static void test_options_and_progress(void **state)
{
    (void)state;
    const char *j0[] = {"campaign", "-j", "0", "scenarios/dry_on.ini", NULL};
    test_expect_cli(j0, 2, "-j: value '0': not a whole number in [1, 256]");
    const char *jx[] = {"campaign", "--jobs=2x", "scenarios/dry_on.ini", NULL};
    test_expect_cli(jx, 2, "-j: value '2x'");
    const char *jend[] = {"campaign", "scenarios/dry_on.ini", "-j", NULL};
    test_expect_cli(jend, 2, "-j needs a number of jobs");
    const char *j257[] = {"campaign", "-j257", "scenarios/dry_on.ini", NULL};
    test_expect_cli(j257, 2, "-j: value '257'");
    const char *resume[] = {"campaign", "--resume", "scenarios/dry_on.ini", NULL};
    test_expect_cli(resume, 2, "--resume needs --out DIR");

    /* stderr is not a terminal here: no progress unless forced. */
    char *err = NULL;
    const char *plain[] = {"campaign", "--jobs", "2", "scenarios/dry_on.ini",
                           "scenarios/dry_off.ini", NULL};
    assert_int_equal(test_run_cli(plain, NULL, &err), 0);
    assert_non_null(err);
    assert_string_equal(err, "");
    free(err);
    const char *forced[] = {"campaign", "--progress", "scenarios/dry_on.ini",
                            "scenarios/dry_off.ini", NULL};
    assert_int_equal(test_run_cli(forced, NULL, &err), 0);
    assert_non_null(err);
    assert_non_null(strstr(err, "campaign: 1/2 done, 0 failed, "));
    assert_non_null(strstr(err, "campaign: 2/2 done, 0 failed, "));
    assert_non_null(strstr(err, " runs/s, ETA "));
    free(err);
    const char *quiet[] = {"campaign", "--progress", "--quiet", "scenarios/dry_on.ini", NULL};
    assert_int_equal(test_run_cli(quiet, NULL, &err), 0);
    assert_non_null(err);
    assert_string_equal(err, "");
    free(err);
    const char *quiet_first[] = {"campaign", "--quiet", "--progress", "scenarios/dry_on.ini", NULL};
    assert_int_equal(test_run_cli(quiet_first, NULL, &err), 0);
    assert_non_null(err);
    assert_string_equal(err, ""); /* --quiet wins */
    free(err);
}

static void test_resume_with_malformed_manifest_exits_2(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "badmanifest");
    assert_int_equal(mkdir(out, 0777), 0);
    assert_int_equal(test_write_file(out, "manifest.tsv",
                                     "# skidproof campaign manifest 1\n"
                                     "scenario\tinput_sha256\tstatus\tfiles\n"
                                     "dry_on\tnothex\tok\t-\n",
                                     NULL, 0), 0);
    char want[TEST_PATH_MAX + 64];
    (void)snprintf(want, sizeof want, "%s/manifest.tsv:3: input_sha256: not 64", out);
    const char *args[] = {"campaign", "scenarios/dry_on.ini", "--out", out, "--resume", NULL};
    test_expect_cli(args, 2, want);
}


/* The pid of a child of parent, 0 if none (Linux /proc). */
static pid_t child_of(pid_t parent)
{
    DIR *d = opendir("/proc");
    if (d == NULL) {
        return 0;
    }
    pid_t found = 0;
    const struct dirent *e;
    while (found == 0 && (e = readdir(d)) != NULL) {
        char path[300];
        (void)snprintf(path, sizeof path, "/proc/%s/stat", e->d_name);
        char *stat_text = e->d_name[0] >= '1' && e->d_name[0] <= '9' ? test_read_file(path) : NULL;
        /* pid (comm) state ppid ...: comm may hold spaces, so after the last ')'. */
        const char *close = stat_text != NULL ? strrchr(stat_text, ')') : NULL;
        char state = 0;
        int ppid = 0;
        if (close != NULL && sscanf(close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent) {
            found = (pid_t)atoi(e->d_name);
        }
        free(stat_text);
    }
    (void)closedir(d);
    return found;
}

static void wait_for_temporary(const char *dir)
{
    for (int tries = 0; tries < 20000 && count_temporaries(dir) == 0; tries++) { /* 20 s */
        struct timespec ms = {0, 1000000L};
        (void)nanosleep(&ms, NULL);
    }
}

static void test_dead_worker_costs_only_its_run(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char so[TEST_PATH_MAX];
    char se[TEST_PATH_MAX];
    char running[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "crash");
    test_join_path(so, sizeof so, test_scratch_dir, "crash_out.txt");
    test_join_path(se, sizeof se, test_scratch_dir, "crash_err.txt");
    test_join_path(running, sizeof running, out, "snow_off");
    const char *args[] = {"campaign", "scenarios/dry_on.ini", "scenarios/snow_off.ini",
                          "scenarios/wet_on.ini", "--out", out, "-j", "1", NULL};
    pid_t pid = spawn_cli(args, so, se);
    assert_true(pid > 0);
    wait_for_temporary(running);
    pid_t worker = child_of(pid);
    if (worker <= 0) {
        (void)kill(pid, SIGKILL);
        (void)waitpid(pid, NULL, 0);
        skip(); /* no /proc to find the worker with */
    }
    assert_int_equal(kill(worker, SIGKILL), 0);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    int status = WEXITSTATUS(wstatus);
    char *table = test_read_file(so);
    char *err = test_read_file(se);
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out, "manifest.tsv");
    char *m = test_read_file(p);
    assert_non_null(table);
    assert_non_null(err);
    assert_non_null(m);
    /* Unless snow_off finished between the check and the kill. */
    if (status != 0) {
        assert_int_equal(status, 1);
        assert_non_null(strstr(err, "ended without a result (wait status 0x9)"));
        assert_non_null(strstr(table, "SIM-FAIL"));
        assert_non_null(strstr(m, "\nsnow_off\t"));
        assert_int_equal(count_rows(m, "\tfailed\t-\n"), 1);
        assert_int_equal(count_rows(m, "\tok\t"), 2);
        assert_false(test_exists(running));
    }
    assert_int_equal(count_temporaries(out), 0);
    test_join_path(p, sizeof p, out, "campaign.csv");
    assert_true(test_exists(p));
    free(table);
    free(err);
    free(m);
}

static void test_progress_on_a_terminal(void **state)
{
    (void)state;
    int master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0 || ptsname(master) == NULL) {
        skip(); /* no pseudo-terminals here */
    }
    char slave_name[256];
    (void)snprintf(slave_name, sizeof slave_name, "%s", ptsname(master));
    pid_t pid = fork();
    if (pid == 0) {
        int tty = open(slave_name, O_RDWR | O_NOCTTY);
        int devnull = open("/dev/null", O_WRONLY);
        if (tty < 0 || devnull < 0 || dup2(tty, 2) < 0 || dup2(devnull, 1) < 0) {
            _exit(126);
        }
        const char *bin = test_cli_binary();
        execl(bin, bin, "campaign", "-j", "2", "scenarios/dry_on.ini", "scenarios/dry_off.ini",
              "scenarios/snow_off.ini", (char *)NULL);
        _exit(127);
    }
    assert_true(pid > 0);
    /* Read while it runs: a pseudo-terminal's buffer is small. */
    char text[8192];
    size_t len = 0;
    for (;;) {
        ssize_t n = read(master, text + len, sizeof text - 1 - len);
        if (n <= 0) {
            break; /* EIO once the campaign has closed the terminal */
        }
        len += (size_t)n;
    }
    text[len] = '\0';
    (void)close(master);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    assert_int_equal(WEXITSTATUS(wstatus), 0);
    /* Redrawn in place: carriage return, the line, clear to end of line;
     * one newline at the end. */
    if (strstr(text, "\rcampaign: 3/3 done, 0 failed, ") == NULL || strstr(text, "\033[K") == NULL
        || text[len - 1] != '\n' || strchr(text, '\n') != text + len - 1) {
        fail_msg("terminal got '%s'", text);
    }
}

static void test_unremovable_old_csv_exits_3(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char csv[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "csvdir");
    test_join_path(csv, sizeof csv, out, "campaign.csv");
    assert_int_equal(mkdir(out, 0777), 0);
    assert_int_equal(mkdir(csv, 0777), 0);
    const char *args[] = {"campaign", "scenarios/dry_on.ini", "--out", out, NULL};
    test_expect_cli(args, 3, "campaign.csv: cannot remove");
}

static void test_resume_distrusts_odd_rows_and_files(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char p[TEST_PATH_MAX];
    char hash[SHA256_HEX_LEN];
    char err[512];
    test_join_path(out, sizeof out, test_scratch_dir, "distrust");
    const char *args[] = {"campaign", "scenarios/dry_on.ini", "scenarios/dry_off.ini",
                          "scenarios/wet_on.ini", "--out", out, NULL};
    assert_int_equal(test_run_cli(args, NULL, NULL), 0);
    ino_t dry_on = inode_of(out, "dry_on/trace.csv");
    ino_t dry_off = inode_of(out, "dry_off/trace.csv");
    ino_t wet_on = inode_of(out, "wet_on/trace.csv");
    /* dry_on: ok but no files listed; dry_off: its summary.json is
     * garbage; wet_on: its summary.json is gone. All three rerun. */
    assert_int_equal(sha256_file_hex("scenarios/dry_on.ini", hash, err, sizeof err), 0);
    char manifest[512];
    (void)snprintf(manifest, sizeof manifest,
                   "# skidproof campaign manifest 1\nscenario\tinput_sha256\tstatus\tfiles\n"
                   "dry_on\t%s\tok\t-\n", hash);
    char keep[TEST_PATH_MAX];
    test_join_path(keep, sizeof keep, out, "manifest.tsv");
    char *old = test_read_file(keep);
    assert_non_null(old);
    const char *rows = strstr(old, "\ndry_off\t");
    assert_non_null(rows);
    char *text = malloc(strlen(manifest) + strlen(rows) + 1);
    assert_non_null(text);
    (void)sprintf(text, "%s%s", manifest, rows + 1);
    free(old);
    assert_int_equal(test_write_file(out, "manifest.tsv", text, NULL, 0), 0);
    free(text);
    test_join_path(p, sizeof p, out, "dry_off");
    assert_int_equal(test_write_file(p, "summary.json", "{\n  oops\n}\n", NULL, 0), 0);
    test_join_path(p, sizeof p, out, "wet_on/summary.json");
    assert_int_equal(unlink(p), 0);
    const char *resume[] = {"campaign", "scenarios/dry_on.ini", "scenarios/dry_off.ini",
                            "scenarios/wet_on.ini", "--out", out, "--resume", NULL};
    assert_int_equal(test_run_cli(resume, NULL, NULL), 0);
    assert_true(inode_of(out, "dry_on/trace.csv") != dry_on);
    assert_true(inode_of(out, "dry_off/trace.csv") != dry_off);
    assert_true(inode_of(out, "wet_on/trace.csv") != wet_on);
}

static void test_manifest_in_the_way_exits_3(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char p[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "manifest_dir");
    test_join_path(p, sizeof p, out, "manifest.tsv");
    assert_int_equal(mkdir(out, 0777), 0);
    assert_int_equal(mkdir(p, 0777), 0);
    const char *args[] = {"campaign", "scenarios/dry_on.ini", "--out", out, NULL};
    test_expect_cli(args, 3, "manifest.tsv: cannot replace: is a directory");
}

/* --out so long that DIR/<scenario> no longer fits a path (4096 bytes)
 * while DIR's own files (".manifest.tsv.tmpXXXXXX": 23 characters) still
 * do: that run fails with status 3 and the manifest says so. */
static void test_too_long_run_path_exits_3(void **state)
{
    (void)state;
    char ini[TEST_PATH_MAX];
    const char *name = "a_scenario_name_of_forty_characters_long";
    char text[128];
    (void)snprintf(text, sizeof text, "[scenario]\nname = %s\nabs_unit = ideal\n", name);
    assert_int_equal(test_write_file(test_scratch_dir, "long_name.ini", text, ini, sizeof ini), 0);
    char out[TEST_PATH_MAX];
    size_t len = (size_t)snprintf(out, sizeof out, "%s", test_scratch_dir);
    const size_t want = TEST_PATH_MAX - 1 - strlen(name); /* DIR/<name> is one too long */
    while (len < want) {
        size_t part = want - len - 1 > 200 ? 200 : want - len - 1;
        out[len++] = '/';
        memset(out + len, 'd', part);
        len += part;
        out[len] = '\0';
    }
    const char *args[] = {"campaign", ini, "--out", out, NULL};
    assert_int_equal(test_run_cli(args, NULL, NULL), 3);
    char p[TEST_PATH_MAX];
    test_join_path(p, sizeof p, out, "manifest.tsv");
    char *m = test_read_file(p);
    assert_non_null(m);
    assert_non_null(strstr(m, "\na_scenario_name_of_forty_characters_long\t"));
    assert_int_equal(count_rows(m, "\tfailed\t-\n"), 1);
    free(m);
}

static void test_no_worker_can_start_exits_1(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char so[TEST_PATH_MAX];
    char se[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "nofiles");
    test_join_path(so, sizeof so, test_scratch_dir, "nofiles_out.txt");
    test_join_path(se, sizeof se, test_scratch_dir, "nofiles_err.txt");
    int o = open(so, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = open(se, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    assert_true(o >= 0 && e >= 0);
    pid_t pid = fork();
    if (pid == 0) {
        /* 0-2, the lock (3) and one more: the worker's pipe needs two. */
        struct rlimit lim = {5, 5};
        if (dup2(o, 1) < 0 || dup2(e, 2) < 0 || close(o) != 0 || close(e) != 0
            || setrlimit(RLIMIT_NOFILE, &lim) != 0) {
            _exit(126);
        }
        const char *bin = test_cli_binary();
        execl(bin, bin, "campaign", "scenarios/dry_on.ini", "--out", out, (char *)NULL);
        _exit(127);
    }
    (void)close(o);
    (void)close(e);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    char *err = test_read_file(se);
    char *table = test_read_file(so);
    assert_non_null(err);
    assert_non_null(table);
    if (WEXITSTATUS(wstatus) != 1 || strstr(err, "cannot start a worker") == NULL
        || strstr(table, "SIM-FAIL") == NULL) {
        fail_msg("status %d, stderr %s, stdout %s", WEXITSTATUS(wstatus), err, table);
    }
    free(err);
    free(table);
}

static void test_failure_and_sigterm_without_out(void **state)
{
    (void)state;
    char bad[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "soft_off.ini",
                                     "[scenario]\nabs_unit = off\n[touchdown]\nsink_rate_mps = 4\n"
                                     "[main_strut]\nspring_force_scale_n = 1000\n"
                                     "damping_quad_ns2pm2 = 0\ndamping_linear_nspm = 0\n",
                                     bad, sizeof bad), 0);
    const char *failing[] = {"campaign", bad, "-j", "2", NULL};
    test_expect_cli(failing, 1, "simulation failed");

    char so[TEST_PATH_MAX];
    char se[TEST_PATH_MAX];
    test_join_path(so, sizeof so, test_scratch_dir, "term_out.txt");
    test_join_path(se, sizeof se, test_scratch_dir, "term_err.txt");
    const char *args[] = {"campaign", "scenarios/snow_off.ini", "scenarios/snow_on.ini",
                          "scenarios/snow_ideal.ini", "scenarios/wetspeed_off.ini",
                          "scenarios/wetspeed_on.ini", "scenarios/wetspeed_ideal.ini",
                          "-j", "1", NULL};
    pid_t pid = spawn_cli(args, so, se);
    assert_true(pid > 0);
    for (int tries = 0; tries < 20000 && child_of(pid) == 0; tries++) {
        struct timespec ms = {0, 1000000L};
        (void)nanosleep(&ms, NULL);
    }
    assert_int_equal(kill(pid, SIGTERM), 0);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    assert_int_equal(WEXITSTATUS(wstatus), 143);
    char *err = test_read_file(se);
    assert_non_null(err);
    assert_non_null(strstr(err, "campaign stopped by SIGTERM: "));
    assert_null(strstr(err, "manifest"));
    free(err);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parallel_equals_serial_byte_for_byte),
        cmocka_unit_test(test_failed_run_same_status_in_parallel),
        cmocka_unit_test(test_status_with_two_violations_is_one_csv_field),
        cmocka_unit_test(test_locked_directory_exits_3),
        cmocka_unit_test(test_stale_temporaries_are_removed),
        cmocka_unit_test(test_resume_skips_complete_runs),
        cmocka_unit_test(test_resume_reruns_a_changed_scenario),
        cmocka_unit_test(test_sigint_leaves_only_complete_runs),
        cmocka_unit_test(test_options_and_progress),
        cmocka_unit_test(test_resume_with_malformed_manifest_exits_2),
        cmocka_unit_test(test_dead_worker_costs_only_its_run),
        cmocka_unit_test(test_progress_on_a_terminal),
        cmocka_unit_test(test_unremovable_old_csv_exits_3),
        cmocka_unit_test(test_resume_distrusts_odd_rows_and_files),
        cmocka_unit_test(test_manifest_in_the_way_exits_3),
        cmocka_unit_test(test_too_long_run_path_exits_3),
        cmocka_unit_test(test_no_worker_can_start_exits_1),
        cmocka_unit_test(test_failure_and_sigterm_without_out),
    };
    return cmocka_run_group_tests(tests, setup, test_scratch_teardown);
}
