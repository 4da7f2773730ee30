/*
 * test_io_hil_codec.c -- the HIL wire format (src/io/hil_codec.c): every
 * message type round-trips; the byte layout is the one docs/protocol.md
 * states; the table-driven CRC-32 is zlib's crc32(); and every codec error
 * outcome (short, bad magic, version, type, length, oversize, CRC) is
 * returned for its case and leaves the message zeroed.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>
#include <zlib.h>

#include "abs_params.h"
#include "hil_codec.h"
#include "hil_msg_equal.h"
#include "hil_params_id.h"

static hil_msg_t sample(uint8_t type)
{
    hil_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = type;
    m.seq = 0x01020304u;
    m.period = 0xA0B0C0D0u;
    switch (type) {
    case HIL_MSG_HELLO:
        m.io = (abs_io_config_t){2000, 48, 560, 32, 380, 20000, 20684};
        break;
    case HIL_MSG_CONFIG:
        m.config = (hil_config_t){7, 38, 0xDEADBEEFu};
        break;
    case HIL_MSG_FRAME:
        m.frame = (abs_frame_t){1022, 1023, 65535, 12, 1, 255, 700};
        m.exec = (abs_exec_in_t){4000, 1, 0x81};
        break;
    case HIL_MSG_OUTPUT:
        m.out = (abs_output_t){4095, 10, 0x3F, 1};
        m.view = (hil_view_t){-123456, 2147483647, -2147483647 - 1, 1, 0, 1};
        break;
    case HIL_MSG_ERROR:
        m.error_code = HIL_ERR_CRC;
        break;
    default:
        break;
    }
    return m;
}

static void round_trip_every_type(void **state)
{
    (void)state;
    for (uint8_t t = 1; t <= HIL_MSG_LAST; t++) {
        hil_msg_t m = sample(t), d;
        uint8_t b[HIL_MAX_FRAME];
        size_t n = hil_encode(&m, b, sizeof b);
        assert_int_equal(n, HIL_HEADER_SIZE + (size_t)hil_payload_length(t) + HIL_CRC_SIZE);
        assert_int_equal(hil_decode(b, n, &d), HIL_OK);
        assert_true(hil_msg_equal(&m, &d));
    }
}

/* The layout of docs/protocol.md, byte by byte, for one FRAME. */
static void frame_layout_is_little_endian(void **state)
{
    (void)state;
    hil_msg_t m = sample(HIL_MSG_FRAME);
    uint8_t b[HIL_MAX_FRAME];
    size_t n = hil_encode(&m, b, sizeof b);
    const uint8_t want[] = {'S', 'K', 3, 3, 16, 0, 0x04, 0x03, 0x02, 0x01, 0xD0, 0xC0, 0xB0, 0xA0,
                            0xFE, 0x03, 0xFF, 0x03, 0xFF, 0xFF, 12, 0, 1, 255, 0xBC, 0x02,
                            0xA0, 0x0F, 1, 0x81};
    assert_int_equal(n, sizeof want + 4);
    assert_memory_equal(b, want, sizeof want);
    uLong z = crc32(0L, b, (uInt)sizeof want);
    assert_int_equal(b[30] | (uint32_t)b[31] << 8 | (uint32_t)b[32] << 16 | (uint32_t)b[33] << 24,
                     (uint32_t)z);
}

static void crc_equals_zlib(void **state)
{
    (void)state;
    uint8_t b[512];
    uint32_t x = 12345u;
    for (size_t i = 0; i < sizeof b; i++) {
        x = x * 1103515245u + 12345u;
        b[i] = (uint8_t)(x >> 16);
    }
    for (size_t n = 0; n <= sizeof b; n += 37) {
        assert_int_equal(hil_crc32(b, n), (uint32_t)crc32(0L, b, (uInt)n));
    }
    assert_int_equal(hil_crc32((const uint8_t *)"123456789", 9), 0xCBF43926u);
}

static void assert_zeroed(const hil_msg_t *m)
{
    hil_msg_t z;
    memset(&z, 0, sizeof z);
    assert_true(hil_msg_equal(m, &z));
}

static size_t good(uint8_t *b, uint8_t type)
{
    hil_msg_t m = sample(type);
    return hil_encode(&m, b, HIL_MAX_FRAME + 8);
}

static void expect(const uint8_t *b, size_t n, int rc)
{
    hil_msg_t d;
    memset(&d, 0x5A, sizeof d);
    assert_int_equal(hil_decode(b, n, &d), rc);
    assert_zeroed(&d);
    assert_non_null(hil_error_text(rc));
}

/* Fix the CRC after a deliberate header change, so that only that fault shows. */
static void recrc(uint8_t *b, size_t body)
{
    uint32_t c = hil_crc32(b, body);
    for (int i = 0; i < 4; i++) {
        b[body + (size_t)i] = (uint8_t)(c >> (8 * i));
    }
}

static void short_frames(void **state)
{
    (void)state;
    uint8_t b[HIL_MAX_FRAME + 8];
    size_t n = good(b, HIL_MSG_OUTPUT);
    for (size_t k = 0; k < n; k++) {
        expect(b, k, HIL_ERR_SHORT);
    }
}

static void bad_magic_version_type(void **state)
{
    (void)state;
    uint8_t b[HIL_MAX_FRAME + 8];
    size_t n = good(b, HIL_MSG_FRAME);
    b[1] = 'X';
    recrc(b, n - 4);
    expect(b, n, HIL_ERR_MAGIC);
    n = good(b, HIL_MSG_FRAME);
    b[2] = 1; /* version 1 had one pedal channel */
    recrc(b, n - 4);
    expect(b, n, HIL_ERR_VERSION);
    n = good(b, HIL_MSG_FRAME);
    b[3] = 0;
    expect(b, n, HIL_ERR_TYPE);
    b[3] = HIL_MSG_LAST + 1;
    expect(b, n, HIL_ERR_TYPE);
}

static void wrong_and_oversized_length(void **state)
{
    (void)state;
    uint8_t b[HIL_MAX_FRAME + 8];
    size_t n = good(b, HIL_MSG_FRAME);
    b[4] = HIL_LEN_FRAME - 1; /* a FRAME must carry exactly 10 bytes */
    expect(b, n, HIL_ERR_LENGTH);
    b[4] = HIL_MAX_PAYLOAD + 1;
    expect(b, n, HIL_ERR_OVERSIZE);
    b[4] = 0xFF;
    b[5] = 0xFF; /* 65535: refused from the header, nothing beyond it is read */
    expect(b, HIL_HEADER_SIZE, HIL_ERR_OVERSIZE);
    n = good(b, HIL_MSG_FRAME);
    b[n] = 0;
    expect(b, n + 1, HIL_ERR_OVERSIZE); /* a byte after the CRC */
    size_t size = 0;
    assert_int_equal(hil_header_check(b, HIL_HEADER_SIZE, &size), HIL_OK);
    assert_int_equal(size, n);
}

static void every_flipped_bit_is_caught(void **state)
{
    (void)state;
    uint8_t b[HIL_MAX_FRAME + 8];
    size_t n = good(b, HIL_MSG_OUTPUT);
    for (size_t i = 0; i < n; i++) {
        for (int bit = 0; bit < 8; bit++) {
            b[i] ^= (uint8_t)(1u << bit);
            hil_msg_t d;
            int rc = hil_decode(b, n, &d);
            assert_int_not_equal(rc, HIL_OK);
            if (i >= HIL_HEADER_SIZE) {
                assert_int_equal(rc, HIL_ERR_CRC); /* payload or CRC bytes */
            }
            b[i] ^= (uint8_t)(1u << bit);
        }
    }
}

static void encode_refuses_small_buffer_and_bad_type(void **state)
{
    (void)state;
    hil_msg_t m = sample(HIL_MSG_OUTPUT);
    uint8_t b[HIL_MAX_FRAME];
    assert_int_equal(hil_encode(&m, b, HIL_MAX_FRAME - 1), 0);
    m.type = 0;
    assert_int_equal(hil_encode(&m, b, sizeof b), 0);
    m.type = 99;
    assert_int_equal(hil_encode(&m, b, sizeof b), 0);
    assert_string_equal(hil_error_text(-1), "unknown HIL outcome");
    assert_string_equal(hil_error_text(HIL_ERR_COUNT), "unknown HIL outcome");
}

/* The identity changes with any parameter and not with the I/O block. */
static void params_id_tracks_the_table(void **state)
{
    (void)state;
    abs_io_config_t io = {2000, 48, 560, 32, 380, 20000, 20684};
    abs_params_t p, q;
    abs_params_default(&p, &io);
    q = p;
    assert_int_equal(hil_params_id(&p), hil_params_id(&q));
    q.io.period_us = 1000;
    assert_int_equal(hil_params_id(&p), hil_params_id(&q));
    q = p;
    q.slip_exit_q10++;
    assert_int_not_equal(hil_params_id(&p), hil_params_id(&q));
    q = p;
    q.drop_rate_kpa_per_s ^= 0x01000000u; /* a high byte of a 32-bit row */
    assert_int_not_equal(hil_params_id(&p), hil_params_id(&q));
    assert_true(hil_param_count() > 30);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(round_trip_every_type),
        cmocka_unit_test(frame_layout_is_little_endian),
        cmocka_unit_test(crc_equals_zlib),
        cmocka_unit_test(short_frames),
        cmocka_unit_test(bad_magic_version_type),
        cmocka_unit_test(wrong_and_oversized_length),
        cmocka_unit_test(every_flipped_bit_is_caught),
        cmocka_unit_test(encode_refuses_small_buffer_and_bad_type),
        cmocka_unit_test(params_id_tracks_the_table),
    };
    return cmocka_run_group_tests_name("io_hil_codec", tests, NULL, NULL);
}
