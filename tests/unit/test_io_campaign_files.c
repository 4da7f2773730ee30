/*
 * test_io_campaign_files.c -- the pieces behind `campaign --out`: SHA-256
 * against the FIPS 180-4 / NIST example vectors, the manifest written and
 * read back (and refused with file:line: column when malformed),
 * summary.json read back exactly as written, the directory lock and the
 * recognition and removal of stale out_set temporaries.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

#include "campaign_manifest.h"
#include "out_file.h"
#include "out_guard.h"
#include "sha256.h"
#include "summary_json.h"
#include "summary_read.h"
#include "test_files.h"

static void hex_of(const char *text, size_t len, char hex[SHA256_HEX_LEN])
{
    sha256_hex_of(text, len, hex);
}

/* The NIST examples (FIPS 180-4): the digest is Nettle's, these check that
 * it is called over the whole input and formatted as expected. */
static void test_sha256_nist_vectors(void **state)
{
    (void)state;
    char hex[SHA256_HEX_LEN];
    hex_of("", 0, hex);
    assert_string_equal(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    hex_of("abc", 3, hex);
    assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const char *two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    hex_of(two, strlen(two), hex);
    assert_string_equal(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

/* A file longer than the reader's 4096-byte buffer: a million 'a'. */
static void test_sha256_of_a_long_file(void **state)
{
    (void)state;
    static char a[1000001];
    memset(a, 'a', 1000000);
    a[1000000] = '\0';
    char path[TEST_PATH_MAX];
    char hex[SHA256_HEX_LEN];
    char err[256];
    assert_int_equal(test_write_file(test_scratch_dir, "million.txt", a, path, sizeof path), 0);
    assert_int_equal(sha256_file_hex(path, hex, err, sizeof err), 0);
    assert_string_equal(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

static void test_sha256_of_a_file(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char hex[SHA256_HEX_LEN];
    char err[256];
    assert_int_equal(test_write_file(test_scratch_dir, "abc.txt", "abc", path, sizeof path), 0);
    assert_int_equal(sha256_file_hex(path, hex, err, sizeof err), 0);
    assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    assert_int_equal(sha256_file_hex("no/such/file.ini", hex, err, sizeof err), -1);
    assert_string_equal(err, "no/such/file.ini: cannot read: No such file or directory");
}

static void test_manifest_round_trip(void **state)
{
    (void)state;
    static manifest_t m;
    static manifest_t back;
    char dir[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    char err[512];
    test_join_path(dir, sizeof dir, test_scratch_dir, "manifest_rt");
    assert_int_equal(mkdir(dir, 0777), 0);
    test_join_path(path, sizeof path, dir, MANIFEST_NAME);
    assert_int_equal(manifest_read(path, &back, err, sizeof err), 1); /* none yet */
    const char *names[3] = {"dry_on", "odd\tname\\with\nescapes\r", "wet_off"};
    const manifest_status_t st[3] = {MANIFEST_OK, MANIFEST_FAILED, MANIFEST_INTERRUPTED};
    m.count = 3;
    for (size_t i = 0; i < 3; i++) {
        (void)snprintf(m.rows[i].name, sizeof m.rows[i].name, "%s", names[i]);
        memset(m.rows[i].input_sha256, (int)('a' + i), SHA256_HEX_LEN - 1);
        m.rows[i].input_sha256[SHA256_HEX_LEN - 1] = '\0';
        m.rows[i].status = st[i];
        (void)snprintf(m.rows[i].files, sizeof m.rows[i].files, "%s",
                       i == 0 ? "trace.csv,summary.json" : "");
    }
    assert_int_equal(manifest_write(dir, &m, err, sizeof err), 0);
    assert_int_equal(test_count_entries(dir), 1); /* no temporary left */
    assert_int_equal(manifest_read(path, &back, err, sizeof err), 0);
    assert_int_equal(back.count, 3);
    for (size_t i = 0; i < 3; i++) {
        assert_string_equal(back.rows[i].name, m.rows[i].name);
        assert_string_equal(back.rows[i].input_sha256, m.rows[i].input_sha256);
        assert_int_equal(back.rows[i].status, m.rows[i].status);
        assert_string_equal(back.rows[i].files, m.rows[i].files);
    }
    assert_non_null(manifest_find(&back, "wet_off"));
    assert_null(manifest_find(&back, "wet_on"));
    char *text = test_read_file(path);
    assert_non_null(text);
    assert_non_null(strstr(text, "\nodd\\tname\\\\with\\nescapes\\r\t"));
    assert_non_null(strstr(text, "\tinterrupted\t-\n"));
    free(text);
}

/* A manifest with body as its rows must be refused with want. */
static void expect_bad_manifest(const char *name, const char *body, const char *want)
{
    static manifest_t m;
    char path[TEST_PATH_MAX];
    char err[512] = "";
    assert_int_equal(test_write_file(test_scratch_dir, name, body, path, sizeof path), 0);
    if (manifest_read(path, &m, err, sizeof err) != -1 || strstr(err, want) == NULL
        || strncmp(err, path, strlen(path)) != 0) {
        fail_msg("%s: got '%s', want '%s'", name, err, want);
    }
    assert_int_equal(m.count, 0);
}

#define HDR "# skidproof campaign manifest 1\nscenario\tinput_sha256\tstatus\tfiles\n"
#define H64 "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef"

static void test_manifest_bad_input_names_line_and_column(void **state)
{
    (void)state;
    expect_bad_manifest("m1.tsv", "", ":0: (header): truncated");
    expect_bad_manifest("m2.tsv", "scenario\tinput_sha256\n", ":1: (header): not a skidproof");
    expect_bad_manifest("m3.tsv", HDR "a\t" H64 "\tok\n", ":3: (row): expected 4 tab-separated");
    expect_bad_manifest("m4.tsv", HDR "a\t" H64 "\tok\t-\nb\tABC\tok\t-\n",
                        ":4: input_sha256: not 64 lower-case hex digits");
    expect_bad_manifest("m5.tsv", HDR "a\t" H64 "\tdone\t-\n",
                        ":3: status: not ok, failed or interrupted");
    expect_bad_manifest("m6.tsv", HDR "a\t" H64 "\tok\t../x\n", ":3: files: not '-' or a");
    expect_bad_manifest("m7.tsv", HDR "a\t" H64 "\tok\t-\na\t" H64 "\tok\t-\n",
                        ":4: scenario: duplicate row");
    expect_bad_manifest("m8.tsv", HDR "a\\q\t" H64 "\tok\t-\n", ":3: scenario: bad escape");
    expect_bad_manifest("m9.tsv", HDR "a\t" H64 "\tok\t-", ":3: (line): missing end of line");
    expect_bad_manifest("m10.tsv", HDR "\t" H64 "\tok\t-\n", ":3: scenario: empty name");
    expect_bad_manifest("m11.tsv", HDR "a\t" H64 "\tok\t-\tx\n", ":3: (row): expected 4");
    expect_bad_manifest("m12.tsv", "# skidproof campaign manifest 1\nname\thash\n",
                        ":2: (header): columns are not scenario, input_sha256, status, files");
    expect_bad_manifest("m13.tsv", HDR "a\t" H64 "\tok\ttrace.csv,\n", ":3: files: not '-'");
    expect_bad_manifest("m16.tsv", HDR "a\t" H64 "\tok\t\n", ":3: files: not '-'");
    expect_bad_manifest("m17.tsv", HDR "a\t" H64 "\tok\t,trace.csv\n", ":3: files: not '-'");
    expect_bad_manifest("m18.tsv", HDR "a\t" H64 "\tok\ttrace.csv,,summary.json\n",
                        ":3: files: not '-'");
    expect_bad_manifest("m19.tsv", HDR "a\t0123456789ABCDEF0123456789abcdef0123456789abcdef0123456789abcdef\tok\t-\n",
                        ":3: input_sha256: not 64 lower-case hex digits");
    char files[200];
    memset(files, 'f', sizeof files - 1);
    files[sizeof files - 1] = '\0';
    char body[512];
    (void)snprintf(body, sizeof body, HDR "a\t" H64 "\tok\t%s\n", files);
    expect_bad_manifest("m20.tsv", body, ":3: files: not '-'");
    char longline[1100];
    memset(longline, 'x', sizeof longline - 2);
    longline[sizeof longline - 2] = '\n';
    longline[sizeof longline - 1] = '\0';
    char *big = malloc(strlen(HDR) + sizeof longline);
    assert_non_null(big);
    (void)sprintf(big, "%s%s", HDR, longline);
    expect_bad_manifest("m21.tsv", big, ":3: (line): line too long");
    free(big);
    /* One row more than a campaign can have. */
    size_t cap = strlen(HDR) + (SCENARIO_LIST_MAX + 1) * 96;
    big = malloc(cap);
    assert_non_null(big);
    size_t used = (size_t)snprintf(big, cap, "%s", HDR);
    for (int i = 0; i <= SCENARIO_LIST_MAX; i++) {
        used += (size_t)snprintf(big + used, cap - used, "s%d\t" H64 "\tok\t-\n", i);
    }
    expect_bad_manifest("m22.tsv", big, ": (row): too many rows");
    free(big);
    expect_bad_manifest("m14.tsv",
                        HDR "a_name_of_sixty_four_characters_is_one_too_long_for_a_scenario_x\t" H64
                            "\tok\t-\n",
                        ":3: scenario: name too long");
    static manifest_t m;
    char err[512];
    char path[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "m15.tsv", HDR "cr\\r\t" H64 "\tok\t-\n",
                                     path, sizeof path), 0);
    assert_int_equal(manifest_read(test_scratch_dir, &m, err, sizeof err), -1); /* a directory */
    assert_non_null(strstr(err, test_scratch_dir));
    char under_file[TEST_PATH_MAX];
    test_join_path(under_file, sizeof under_file, test_scratch_dir, "m15.tsv/x");
    assert_int_equal(manifest_read(under_file, &m, err, sizeof err), -1);
    assert_non_null(strstr(err, "cannot open: Not a directory"));
    assert_int_equal(manifest_read(path, &m, err, sizeof err), 0);
    assert_string_equal(m.rows[0].name, "cr\r");
}

static int fail_manifest(const char *final_path)
{
    return strstr(final_path, MANIFEST_NAME) != NULL;
}

static void test_manifest_write_error_is_reported(void **state)
{
    (void)state;
    static manifest_t m;
    char err[512] = "";
    m.count = 0;
    out_file_fault_hook = fail_manifest;
    int rc = manifest_write(test_scratch_dir, &m, err, sizeof err);
    out_file_fault_hook = NULL;
    assert_int_equal(rc, -1);
    assert_non_null(strstr(err, "manifest.tsv: write error"));
    char missing[TEST_PATH_MAX];
    test_join_path(missing, sizeof missing, test_scratch_dir, "no/such/dir");
    assert_int_equal(manifest_write(missing, &m, err, sizeof err), -1);
    assert_non_null(strstr(err, "cannot create"));
}

static void test_summary_reads_back_exactly(void **state)
{
    (void)state;
    static scenario_file_t f;
    sim_summary_t s;
    memset(&s, 0, sizeof s);
    (void)snprintf(f.name, sizeof f.name, "rt_on");
    (void)snprintf(f.group, sizeof f.group, "rt {group},");
    s.abs_unit = SIM_ABS_ON;
    s.stopped = 1;
    s.stop_distance_m = 543.12512830681999;
    s.stop_time_s = 1.0 / 3.0;
    s.ideal_stop_distance_m = NAN;
    s.antiskid_efficiency = 0.1 + 0.2;
    s.max_slip_after_spinup = 5e-324;
    s.spinup_slip_peak = 1.0 - 0x1p-53;
    s.spinup_end_time_s = 0.43599999999999983;
    s.locked_wheel_time_s = 0.0;
    s.peak_pressure_pa = 20684060.210590422;
    s.brake_energy_j = 1.2672076131930751e8;
    s.runway_mu_max = 0.8;
    s.touchdown_speed_mps = 69.744667938008604;
    s.touchdown_sink_rate_mps = 1.0423944815931538;
    s.violations = 0x5u;
    char path[TEST_PATH_MAX];
    test_join_path(path, sizeof path, test_scratch_dir, "summary_rt.json");
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    assert_int_equal(summary_json_write(fp, &f, "x/rt_on.ini", &s), 0);
    assert_int_equal(fclose(fp), 0);
    sim_summary_t back;
    char err[512];
    if (summary_json_read(path, &back, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(back.abs_unit, SIM_ABS_ON);
    assert_int_equal(back.stopped, 1);
    assert_true(back.stop_distance_m == s.stop_distance_m);
    assert_true(back.stop_time_s == s.stop_time_s);
    assert_true(isnan(back.ideal_stop_distance_m));
    assert_true(back.antiskid_efficiency == s.antiskid_efficiency);
    assert_true(back.max_slip_after_spinup == s.max_slip_after_spinup);
    assert_true(back.spinup_slip_peak == s.spinup_slip_peak);
    assert_true(back.spinup_end_time_s == s.spinup_end_time_s);
    assert_true(back.peak_pressure_pa == s.peak_pressure_pa);
    assert_true(back.brake_energy_j == s.brake_energy_j);
    assert_true(back.runway_mu_max == s.runway_mu_max);
    assert_true(back.touchdown_speed_mps == s.touchdown_speed_mps);
    assert_true(back.touchdown_sink_rate_mps == s.touchdown_sink_rate_mps);
    assert_int_equal(back.violations, 0x5u);
}

static void expect_bad_summary(const char *name, const char *text, const char *want)
{
    char path[TEST_PATH_MAX];
    char err[512] = "";
    sim_summary_t s;
    assert_int_equal(test_write_file(test_scratch_dir, name, text, path, sizeof path), 0);
    if (summary_json_read(path, &s, err, sizeof err) != -1 || strstr(err, want) == NULL) {
        fail_msg("%s: got '%s', want '%s'", name, err, want);
    }
}

static void test_summary_bad_input_names_line_and_key(void **state)
{
    (void)state;
    expect_bad_summary("s1.json", "{\n  \"stop_time_s\": 1.5x,\n}\n",
                       "s1.json:2: stop_time_s: not a number: '1.5x'");
    expect_bad_summary("s2.json", "{\n  \"stopped\": yes\n}\n",
                       "s2.json:2: stopped: not true or false: 'yes'");
    expect_bad_summary("s3.json", "{\n  \"abs_unit\": \"auto\"\n}\n",
                       "s3.json:2: abs_unit: not off, ideal or on");
    expect_bad_summary("s4.json", "{\n  \"violations\": [\"SR-99\"]\n}\n",
                       "s4.json:2: violations: unknown requirement ID 'SR-99'");
    expect_bad_summary("s5.json", "{\n  \"stopped\": true\n}\n", "s5.json: missing key 'abs_unit'");
    expect_bad_summary("s6.json", "{\n  \"stopped\": true,\n  \"stopped\": true\n}\n",
                       "s6.json:3: stopped: duplicate key");
    expect_bad_summary("s7.json", "{\n  oops\n}\n", "s7.json:2: (line): not a \"key\": value");
    expect_bad_summary("s9.json", "{\n  \"violations\": SR-05\n}\n",
                       "s9.json:2: violations: not a list: 'SR-05'");
    expect_bad_summary("s10.json", "{\n  \"stopped\" true\n}\n",
                       "s10.json:2: (line): not a \"key\": value member");
    expect_bad_summary("s11.json", "{\n  \"a\": {\n    \"b\": {\n",
                       "s11.json:3: b: nested too deep");
    char longline[1200];
    memset(longline, ' ', sizeof longline);
    memcpy(longline, "{\n", 2);
    memcpy(longline + sizeof longline - 3, "1\n", 3);
    expect_bad_summary("s12.json", longline, "s12.json:2: (line): longer than");
    expect_bad_summary("s13.json", "{\n  \"stop_time_s\": 1e999\n}\n", "s13.json:2: stop_time_s");
    expect_bad_summary("s14.json", "{\n  \"violations\": [\n}\n", "s14.json:2: violations: not a");
    expect_bad_summary("s15.json", "{\n  \"violations\": \"SR-05\"]\n}\n", "s15.json:2: violations");
    expect_bad_summary("s16.json", "{\n  \"violations\": [\"\"]\n}\n", "s16.json:2: violations");
    expect_bad_summary("s17.json", "{\n  \"violations\": [\"SR-05]\n}\n", "s17.json:2: violations");
    expect_bad_summary("s18.json",
                       "{\n  \"violations\": [\"SR-05-and-a-name-much-longer-than-any-ID-of-"
                       "the-monitors-is-at-least-sixty-four\"]\n}\n", "s18.json:2: violations: not a list of");
    expect_bad_summary("s19.json", "{\n  \"stopped\"\n}\n", "s19.json:2: (line)");
    expect_bad_summary("s20.json",
                       "{\n  \"a_key_longer_than_sixty_four_characters_is_not_one_the_writer_"
                       "ever_writes\": 1\n}\n", "s20.json:2: (line)");
    expect_bad_summary("s21.json", "{\n  \"stopped\": \n}\n", "s21.json:2: stopped: not true");
    expect_bad_summary("s22.json", "{\n{\n", "s22.json:2: (line)");
    expect_bad_summary("s23.json", "}\n", "s23.json:1: (line)");
    expect_bad_summary("s24.json", "\"stopped\": true\n", "s24.json:1: (line)");
    expect_bad_summary("s25.json", "{\n  \"stopped\": false\n}", "s25.json: missing key 'abs_unit'");
    expect_bad_summary("s8.json", "{\n  \"violations\": [\"SR-05\" \"SR-06\"]\n}\n",
                       "s8.json:2: violations: not a list of requirement IDs");
    sim_summary_t s;
    char err[512];
    assert_int_equal(summary_json_read("no/such/summary.json", &s, err, sizeof err), -1);
    assert_non_null(strstr(err, "no/such/summary.json: cannot open"));
}

static void test_temporary_names(void **state)
{
    (void)state;
    assert_true(out_is_temporary(".trace.csv.tmpAbC123"));
    assert_true(out_is_temporary(".campaign.csv.tmp000000"));
    assert_true(out_is_temporary(".x.tmpzzzzzz"));
    assert_false(out_is_temporary("trace.csv"));
    assert_false(out_is_temporary("trace.csv.tmpAbC123"));   /* not hidden */
    assert_false(out_is_temporary(".trace.csv.tmpAbC12"));    /* five characters */
    assert_false(out_is_temporary(".trace.csv.tmpAbC12-"));   /* not mkstemp's alphabet */
    assert_false(out_is_temporary(".skidproof.lock"));
    assert_false(out_is_temporary(".tmpAbC123"));
}

static void test_sweep_removes_only_temporaries(void **state)
{
    (void)state;
    char dir[TEST_PATH_MAX];
    char sub[TEST_PATH_MAX];
    char err[512];
    test_join_path(dir, sizeof dir, test_scratch_dir, "sweep");
    assert_int_equal(mkdir(dir, 0777), 0);
    test_join_path(sub, sizeof sub, dir, ".dir.tmpAAAAAA"); /* a directory: kept */
    assert_int_equal(mkdir(sub, 0777), 0);
    assert_int_equal(test_write_file(dir, ".trace.csv.tmpAbC123", "x", NULL, 0), 0);
    assert_int_equal(test_write_file(dir, ".summary.json.tmpXyZ789", "x", NULL, 0), 0);
    assert_int_equal(test_write_file(dir, "trace.csv", "keep", NULL, 0), 0);
    size_t removed = 0;
    size_t left = 99;
    assert_int_equal(out_sweep_temporaries(dir, &removed, &left, err, sizeof err), 0);
    assert_int_equal(removed, 2);
    assert_int_equal(left, 2);
    assert_int_equal(test_count_entries(dir), 2);
    test_join_path(sub, sizeof sub, dir, "trace.csv"); /* a file: nothing to sweep */
    assert_int_equal(out_sweep_temporaries(sub, &removed, &left, err, sizeof err), 0);
    assert_int_equal(removed, 2);
    test_join_path(sub, sizeof sub, dir, "missing");
    assert_int_equal(out_sweep_temporaries(sub, &removed, &left, err, sizeof err), 0);
    assert_int_equal(removed, 2);
    assert_int_equal(left, 0);
}

static void test_lock_is_exclusive(void **state)
{
    (void)state;
    char dir[TEST_PATH_MAX];
    char err[512];
    test_join_path(dir, sizeof dir, test_scratch_dir, "locked");
    assert_int_equal(mkdir(dir, 0777), 0);
    int fd = -1;
    int fd2 = -1;
    assert_int_equal(out_dir_lock(dir, &fd, err, sizeof err), 0);
    /* flock conflicts between open file descriptions, even in one process. */
    assert_int_equal(out_dir_lock(dir, &fd2, err, sizeof err), 1);
    assert_non_null(strstr(err, dir));
    assert_non_null(strstr(err, "in use by another campaign"));
    out_dir_unlock(fd);
    assert_int_equal(out_dir_lock(dir, &fd2, err, sizeof err), 0);
    out_dir_unlock(fd2);
    char missing[TEST_PATH_MAX];
    test_join_path(missing, sizeof missing, dir, "none");
    assert_int_equal(out_dir_lock(missing, &fd, err, sizeof err), -1);
    assert_non_null(strstr(err, "cannot create lock file"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sha256_nist_vectors),
        cmocka_unit_test(test_sha256_of_a_file),
        cmocka_unit_test(test_sha256_of_a_long_file),
        cmocka_unit_test(test_manifest_round_trip),
        cmocka_unit_test(test_manifest_bad_input_names_line_and_column),
        cmocka_unit_test(test_manifest_write_error_is_reported),
        cmocka_unit_test(test_summary_reads_back_exactly),
        cmocka_unit_test(test_summary_bad_input_names_line_and_key),
        cmocka_unit_test(test_temporary_names),
        cmocka_unit_test(test_sweep_removes_only_temporaries),
        cmocka_unit_test(test_lock_is_exclusive),
    };
    return cmocka_run_group_tests(tests, test_scratch_setup, test_scratch_teardown);
}
