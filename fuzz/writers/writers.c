/*
 * writers.c -- libFuzzer harness of the run output writers.
 *
 * Targets: trace_csv_header, trace_csv_row, trace_csv_on_row
 * (src/io/trace_csv.c), summary_json_write and summary_abs_unit_name
 * (src/io/summary_json.c), the json_writer.c primitives beneath it, and
 * sim_trace_value (src/sim/trace.c).
 *
 * Input: a selector byte, then raw IEEE doubles (NaN, infinities,
 * denormals, huge values) and integers for every field of a trace row or of
 * a run summary, and arbitrary bytes (controls, quotes, backslashes, bytes
 * >= 0x80) for the scenario labels and the source path. The output goes to
 * an in-memory stream; with bit 1 of the selector it goes to a stream that
 * accepts only N bytes and then fails, as a full disk would.
 *
 * Oracle (trace_csv.h, summary_json.h, json_writer.h; aborts):
 *  - CSV: the header has one field per sim_trace_columns entry; a row has
 *    exactly that many fields and one final newline; a field is empty
 *    exactly when the value is non-finite; integer columns are plain
 *    integers equal to the value; double columns parse back to the value
 *    within 9 significant digits;
 *  - JSON: the output is one RFC 8259 JSON object (strict grammar, control
 *    characters escaped, valid UTF-8, no NaN/Infinity), and the "scenario",
 *    "group" and "source" strings decode back to the labels, with U+FFFD
 *    for each byte that is not part of valid UTF-8 (json_writer.h);
 *  - on an unbuffered stream that fails after N bytes, a writer returns -1
 *    exactly when its output did not fit (it checks every write itself).
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "summary_json.h"
#include "trace_csv.h"
#include "../common/fuzz_bytes.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define OUT_MAX 65536u

static void fail(const char *what, const char *out)
{
    fprintf(stderr, "writers oracle violated: %s\n--- output ---\n%s\n---\n", what,
            out != NULL ? out : "");
    abort();
}

/* ---- an output stream that keeps at most `limit` bytes, then fails ---- */
typedef struct sink {
    char buf[OUT_MAX + 1];
    size_t len;
    size_t limit;
} sink_t;

static ssize_t sink_write(void *cookie, const char *b, size_t n)
{
    sink_t *s = cookie;
    if (s->len + n > s->limit) {
        size_t room = s->limit - s->len;
        memcpy(s->buf + s->len, b, room);
        s->len += room;
        return room > 0 ? (ssize_t)room : -1;
    }
    memcpy(s->buf + s->len, b, n);
    s->len += n;
    return (ssize_t)n;
}

/* Unbuffered when limited, so that a failing write shows at the call that
 * made it and the writer itself must report it (not only fclose). */
static FILE *sink_open(sink_t *s, size_t limit)
{
    s->len = 0;
    s->limit = limit < OUT_MAX ? limit : OUT_MAX;
    cookie_io_functions_t io = {NULL, sink_write, NULL, NULL};
    FILE *fp = fopencookie(s, "w", io);
    if (fp == NULL) {
        abort();
    }
    if (limit < OUT_MAX && setvbuf(fp, NULL, _IONBF, 0) != 0) {
        abort();
    }
    return fp;
}

/* Close and terminate; 0 if the stream reported no error. */
static int sink_close(sink_t *s, FILE *fp)
{
    int bad = fflush(fp) != 0 || ferror(fp);
    bad |= fclose(fp) != 0;
    s->buf[s->len] = '\0';
    return bad ? -1 : 0;
}

static double draw_double(fuzz_bytes_t *b)
{
    static const double specials[8] = {NAN, INFINITY, -INFINITY, -0.0, 5e-324, 1e308, -1e-308, 0.1};
    const uint8_t k = fb_u8(b);
    if ((k & 3u) == 0u) {
        return specials[(k >> 2) % 8u];
    }
    if ((k & 3u) == 1u) {
        return (double)(int16_t)fb_u16(b) / 8.0;
    }
    return fb_double_bits(b);
}

static void draw_text(fuzz_bytes_t *b, char *dst, size_t cap)
{
    size_t n = fb_u8(b) % cap;
    size_t i = 0;
    for (; i < n; i++) {
        uint8_t c = fb_u8(b);
        dst[i] = (char)(c == 0u ? 'x' : c);
    }
    dst[i] = '\0';
}

/* ---- CSV checks ---- */
static void check_csv_row(const char *out, const sim_trace_row_t *row)
{
    const char *p = out;
    for (size_t i = 0; i < sim_trace_column_count; i++) {
        const sim_trace_column_t *c = &sim_trace_columns[i];
        const char *end = p + strcspn(p, ",\n");
        if (*end == '\0') {
            fail("CSV row has fewer fields than columns", out);
        }
        if ((*end == '\n') != (i + 1 == sim_trace_column_count)) {
            fail("CSV row field count differs from the column count", out);
        }
        const double v = sim_trace_value(row, c);
        const size_t len = (size_t)(end - p);
        if (!isfinite(v)) {
            if (len != 0) {
                fail("non-finite value not written as an empty field", out);
            }
        } else {
            char field[64];
            if (len == 0 || len >= sizeof field) {
                fail("finite value written as an empty or over-long field", out);
            }
            memcpy(field, p, len);
            field[len] = '\0';
            if (c->type == SIM_COL_U32 && strspn(field, "0123456789") != len) {
                fail("integer column not written as a plain integer", out);
            }
            char *stop;
            double back = strtod(field, &stop);
            if (*stop != '\0') {
                fail("field does not parse as a number", out);
            }
            double tol = c->type == SIM_COL_U32 ? 0.0 : fabs(v) * 1e-8 + 1e-320;
            if (fabs(back - v) > tol) {
                fail("field does not parse back to the value", out);
            }
        }
        p = end + 1;
    }
    if (*p != '\0') {
        fail("CSV row has text after its newline", out);
    }
}

static void check_csv_header(const char *out)
{
    size_t commas = 0;
    for (const char *p = out; *p != '\0'; p++) {
        commas += *p == ',';
    }
    size_t n = strlen(out);
    if (n == 0 || out[n - 1] != '\n' || strchr(out, '\n') != out + n - 1 ||
        commas + 1 != sim_trace_column_count) {
        fail("CSV header is not one line with one field per column", out);
    }
}

/* ---- strict JSON validator (RFC 8259) ---- */
typedef struct jcur {
    const char *p;
    const char *out;
} jcur_t;

static void ws(jcur_t *j)
{
    while (*j->p == ' ' || *j->p == '\t' || *j->p == '\n' || *j->p == '\r') {
        j->p++;
    }
}

static size_t utf8_len(const unsigned char *s)
{
    if (s[0] < 0x80u) return 1;
    if (s[0] >= 0xC2u && s[0] <= 0xDFu) return (s[1] & 0xC0u) == 0x80u ? 2u : 0u;
    if (s[0] >= 0xE0u && s[0] <= 0xEFu) {
        if ((s[1] & 0xC0u) != 0x80u || (s[2] & 0xC0u) != 0x80u) return 0;
        if (s[0] == 0xE0u && s[1] < 0xA0u) return 0;          /* overlong */
        if (s[0] == 0xEDu && s[1] >= 0xA0u) return 0;         /* surrogate */
        return 3;
    }
    if (s[0] >= 0xF0u && s[0] <= 0xF4u) {
        if ((s[1] & 0xC0u) != 0x80u || (s[2] & 0xC0u) != 0x80u || (s[3] & 0xC0u) != 0x80u) return 0;
        if (s[0] == 0xF0u && s[1] < 0x90u) return 0;
        if (s[0] == 0xF4u && s[1] >= 0x90u) return 0;
        return 4;
    }
    return 0;
}

/* Parse a string; decoded bytes (escapes resolved, \u00XX only as bytes)
 * into dec when not NULL. */
static void jstring(jcur_t *j, char *dec, size_t cap)
{
    size_t n = 0;
    if (*j->p != '"') fail("JSON: string expected", j->out);
    j->p++;
    for (;;) {
        unsigned char c = (unsigned char)*j->p;
        char d;
        if (c == '"') break;
        if (c < 0x20u) fail("JSON: unescaped control character or end in a string", j->out);
        if (c == '\\') {
            j->p++;
            switch (*j->p) {
            case '"': d = '"'; break;
            case '\\': d = '\\'; break;
            case '/': d = '/'; break;
            case 'b': d = '\b'; break;
            case 'f': d = '\f'; break;
            case 'n': d = '\n'; break;
            case 'r': d = '\r'; break;
            case 't': d = '\t'; break;
            case 'u': {
                unsigned v = 0;
                for (int k = 1; k <= 4; k++) {
                    char h = j->p[k];
                    unsigned x = (h >= '0' && h <= '9') ? (unsigned)(h - '0')
                               : (h >= 'a' && h <= 'f') ? (unsigned)(h - 'a' + 10)
                               : (h >= 'A' && h <= 'F') ? (unsigned)(h - 'A' + 10) : 99u;
                    if (x > 15u) fail("JSON: bad \\u escape", j->out);
                    v = v * 16u + x;
                }
                j->p += 5;
                if (v >= 0xD800u && v <= 0xDFFFu) fail("JSON: lone surrogate escape", j->out);
                unsigned char u[3];
                size_t ul = 0;
                if (v < 0x80u) {
                    u[ul++] = (unsigned char)v;
                } else if (v < 0x800u) {
                    u[ul++] = (unsigned char)(0xC0u | (v >> 6));
                    u[ul++] = (unsigned char)(0x80u | (v & 0x3Fu));
                } else {
                    u[ul++] = (unsigned char)(0xE0u | (v >> 12));
                    u[ul++] = (unsigned char)(0x80u | ((v >> 6) & 0x3Fu));
                    u[ul++] = (unsigned char)(0x80u | (v & 0x3Fu));
                }
                for (size_t k = 0; k < ul; k++) {
                    if (dec != NULL && n + 1 < cap) dec[n++] = (char)u[k];
                }
                continue;
            }
            default: fail("JSON: bad escape", j->out); d = 0; break;
            }
            j->p++;
            if (dec != NULL && n + 1 < cap) dec[n++] = d;
            continue;
        }
        size_t l = utf8_len((const unsigned char *)j->p);
        if (l == 0) fail("JSON: string is not valid UTF-8", j->out);
        for (size_t k = 0; k < l; k++) {
            if (dec != NULL && n + 1 < cap) dec[n++] = j->p[k];
        }
        j->p += l;
    }
    j->p++;
    if (dec != NULL) dec[n] = '\0';
}

static void jnumber(jcur_t *j)
{
    const char *p = j->p;
    if (*p == '-') p++;
    if (*p == '0') {
        p++;
    } else if (*p >= '1' && *p <= '9') {
        while (*p >= '0' && *p <= '9') p++;
    } else {
        fail("JSON: bad value", j->out);
    }
    if (*p == '.') {
        p++;
        if (!(*p >= '0' && *p <= '9')) fail("JSON: bad fraction", j->out);
        while (*p >= '0' && *p <= '9') p++;
    }
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') p++;
        if (!(*p >= '0' && *p <= '9')) fail("JSON: bad exponent", j->out);
        while (*p >= '0' && *p <= '9') p++;
    }
    j->p = p;
}

typedef struct labels {
    char scenario[256];
    char group[256];
    char source[1024];
    int has_source;
} labels_t;

static void jvalue(jcur_t *j, int depth, labels_t *lab);

static void jobject(jcur_t *j, int depth, labels_t *lab)
{
    if (depth > 8) fail("JSON: nesting deeper than the writer produces", j->out);
    j->p++; /* '{' */
    ws(j);
    if (*j->p == '}') {
        j->p++;
        return;
    }
    for (;;) {
        char key[64];
        ws(j);
        jstring(j, key, sizeof key);
        ws(j);
        if (*j->p != ':') fail("JSON: ':' expected", j->out);
        j->p++;
        ws(j);
        char *dst = NULL;
        size_t cap = 0;
        if (depth == 0 && lab != NULL && *j->p == '"') {
            if (strcmp(key, "scenario") == 0) { dst = lab->scenario; cap = sizeof lab->scenario; }
            if (strcmp(key, "group") == 0) { dst = lab->group; cap = sizeof lab->group; }
            if (strcmp(key, "source") == 0) { dst = lab->source; cap = sizeof lab->source; lab->has_source = 1; }
        }
        if (dst != NULL) {
            jstring(j, dst, cap);
        } else {
            jvalue(j, depth, lab);
        }
        ws(j);
        if (*j->p == ',') {
            j->p++;
            continue;
        }
        if (*j->p != '}') fail("JSON: ',' or '}' expected", j->out);
        j->p++;
        return;
    }
}

static void jvalue(jcur_t *j, int depth, labels_t *lab)
{
    ws(j);
    if (*j->p == '{') {
        jobject(j, depth + 1, lab);
    } else if (*j->p == '[') {
        /* the writer's lists (violations) hold strings only */
        j->p++;
        ws(j);
        if (*j->p == ']') {
            j->p++;
            return;
        }
        for (;;) {
            ws(j);
            if (*j->p != '"') fail("JSON: a list holds strings", j->out);
            jstring(j, NULL, 0);
            ws(j);
            if (*j->p == ',') {
                j->p++;
                continue;
            }
            if (*j->p != ']') fail("JSON: ',' or ']' expected", j->out);
            j->p++;
            return;
        }
    } else if (*j->p == '"') {
        jstring(j, NULL, 0);
    } else if (strncmp(j->p, "true", 4) == 0) {
        j->p += 4;
    } else if (strncmp(j->p, "false", 5) == 0) {
        j->p += 5;
    } else if (strncmp(j->p, "null", 4) == 0) {
        j->p += 4;
    } else {
        jnumber(j);
    }
}

/* What json_writer.h promises a string decodes to: the text itself where
 * it is UTF-8 (RFC 3629), U+FFFD (EF BF BD) for each byte that does not
 * start a valid sequence. */
static void expected_text(const char *in, char *out, size_t cap)
{
    size_t n = 0;
    const unsigned char *p = (const unsigned char *)in;
    while (*p != '\0' && n + 4 < cap) {
        size_t l = utf8_len(p);
        if (l == 0) {
            out[n++] = (char)0xEF;
            out[n++] = (char)0xBF;
            out[n++] = (char)0xBD;
            p++;
        } else {
            for (size_t k = 0; k < l; k++) out[n++] = (char)p[k];
            p += l;
        }
    }
    out[n] = '\0';
}

static void check_json(const char *out, size_t len, const scenario_file_t *f, const char *src)
{
    static char want_name[256], want_group[256], want_src[1024];
    expected_text(f->name, want_name, sizeof want_name);
    expected_text(f->group, want_group, sizeof want_group);
    if (src != NULL) {
        expected_text(src, want_src, sizeof want_src);
    }
    if (strlen(out) != len) fail("JSON output contains a NUL byte", out);
    static labels_t lab;
    memset(&lab, 0, sizeof lab);
    jcur_t j = {out, out};
    ws(&j);
    if (*j.p != '{') fail("JSON: output is not an object", out);
    jobject(&j, 0, &lab);
    ws(&j);
    if (*j.p != '\0') fail("JSON: text after the object", out);
    if (strcmp(lab.scenario, want_name) != 0 || strcmp(lab.group, want_group) != 0) {
        fail("JSON: scenario/group strings do not decode to the labels", out);
    }
    if ((src != NULL) != (lab.has_source != 0) || (src != NULL && strcmp(lab.source, want_src) != 0)) {
        fail("JSON: source string does not decode to the source path", out);
    }
}

/* Labels use bytes 0x01..0xFF (valid UTF-8 or not). */
static void fuzz_summary(fuzz_bytes_t *b, int limited, size_t limit)
{
    static scenario_file_t f;
    static sim_summary_t s;
    static char src[512];
    static sink_t full;
    static sink_t part;
    scenario_file_default(&f);
    draw_text(b, f.name, sizeof f.name);
    draw_text(b, f.group, sizeof f.group);
    const int with_src = (fb_u8(b) & 1u) != 0u;
    if (with_src) {
        draw_text(b, src, 256);
    }
    f.sc.sim.stop_speed_mps = draw_double(b);
    s.abs_unit = (sim_abs_kind_t)(fb_u8(b) % 4u);
    s.stopped = (int)(int8_t)fb_u8(b);
    s.wheels_locked = (int)(int8_t)fb_u8(b);
    double *d[] = {&s.stop_distance_m, &s.stop_time_s, &s.ideal_stop_distance_m,
                   &s.antiskid_efficiency, &s.max_slip_after_spinup, &s.locked_wheel_time_s,
                   &s.peak_pressure_pa, &s.brake_energy_j, &s.runway_mu_max, &s.touchdown_time_s,
                   &s.touchdown_speed_mps, &s.touchdown_sink_rate_mps, &s.touchdown_pitch_rad,
                   &s.nose_touchdown_time_s, &s.end_time_s, &s.spinup_slip_peak,
                   &s.spinup_slip_peak_time_s, &s.spinup_end_time_s};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
        *d[i] = draw_double(b);
    }
    s.plant_steps = (long)(int64_t)fb_u64(b);
    if (summary_abs_unit_name(s.abs_unit) == NULL) fail("unit name NULL", "");
    const char *sp = with_src ? src : NULL;
    FILE *fp = sink_open(&full, OUT_MAX);
    int rc = summary_json_write(fp, &f, sp, &s);
    int crc = sink_close(&full, fp);
    if (rc != 0 || crc != 0) fail("summary_json_write failed on an unlimited stream", full.buf);
    check_json(full.buf, full.len, &f, sp);
    if (limited) {
        fp = sink_open(&part, limit);
        rc = summary_json_write(fp, &f, sp, &s);
        crc = sink_close(&part, fp);
        if (part.len < full.len && rc == 0) {
            fail("summary_json_write reported success on a failing stream", part.buf);
        }
        if (part.len == full.len && (rc != 0 || crc != 0)) {
            fail("summary_json_write failed although everything fitted", part.buf);
        }
    }
}

static void fuzz_trace(fuzz_bytes_t *b, int limited, size_t limit)
{
    static sink_t full;
    static sink_t part;
    sim_trace_row_t row;
    memset(&row, 0, sizeof row);
    for (size_t i = 0; i < sim_trace_column_count; i++) {
        const sim_trace_column_t *c = &sim_trace_columns[i];
        if (c->type == SIM_COL_U32) {
            uint32_t v = fb_u32(b);
            memcpy((char *)&row + c->offset, &v, sizeof v);
        } else {
            double v = draw_double(b);
            memcpy((char *)&row + c->offset, &v, sizeof v);
        }
    }
    FILE *fp = sink_open(&full, OUT_MAX);
    int rc = trace_csv_header(fp);
    int crc = sink_close(&full, fp);
    if (rc != 0 || crc != 0) fail("trace_csv_header failed on an unlimited stream", full.buf);
    check_csv_header(full.buf);
    fp = sink_open(&full, OUT_MAX);
    rc = trace_csv_on_row(&row, fp);
    crc = sink_close(&full, fp);
    if (rc != 0 || crc != 0) fail("trace_csv_on_row failed on an unlimited stream", full.buf);
    check_csv_row(full.buf, &row);
    if (limited) {
        fp = sink_open(&part, limit);
        rc = trace_csv_row(fp, &row);
        crc = sink_close(&part, fp);
        if (part.len < full.len && rc == 0) {
            fail("trace_csv_row reported success on a failing stream", part.buf);
        }
        if (part.len == full.len && (rc != 0 || crc != 0)) {
            fail("trace_csv_row failed although everything fitted", part.buf);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_bytes_t b;
    fb_init(&b, data, size);
    const uint8_t sel = fb_u8(&b);
    const int limited = (sel & 2u) != 0u;
    const size_t limit = fb_u16(&b) % 1200u;
    if ((sel & 1u) != 0u) {
        fuzz_summary(&b, limited, limit);
    } else {
        fuzz_trace(&b, limited, limit);
    }
    return 0;
}
