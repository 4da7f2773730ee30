/*
 * hil_codec.h -- the wire format between the simulator and an external
 * anti-skid unit (docs/protocol.md): pure encoder and decoder.
 *
 * No I/O, no heap, no libc: the unit's side parses untrusted bytes with this
 * code, so it is kept small enough for WP (proof module "hil", mk/proof.mk)
 * to show that no input bytes cause a runtime error and that every decoded
 * field is exactly the little-endian value of its bytes. Every field is
 * written and read byte by byte: the layout does not depend on the host's
 * endianness, alignment or struct padding.
 *
 * Frame: header (14 bytes) | payload (length bytes) | CRC-32 (4 bytes)
 *   0  magic 'S' 'K'        2  version (HIL_VERSION)   3  type (HIL_MSG_*)
 *   4  payload length u16   6  sequence number u32    10  period index u32
 * CRC-32 (IEEE 802.3, the one of zlib's crc32()) over header and payload,
 * stored little-endian after the payload.
 */
#ifndef SKIDPROOF_HIL_CODEC_H
#define SKIDPROOF_HIL_CODEC_H

#include <stddef.h>
#include <stdint.h>

#include "abs_exec_in.h"
#include "abs_frame.h"

#define HIL_MAGIC0 0x53u /* 'S' */
#define HIL_MAGIC1 0x4Bu /* 'K' */
#define HIL_VERSION 3u
#define HIL_HEADER_SIZE 14u
#define HIL_CRC_SIZE 4u
#define HIL_MAX_PAYLOAD 20u /* the largest payload of any type (OUTPUT) */
#define HIL_MAX_FRAME (HIL_HEADER_SIZE + HIL_MAX_PAYLOAD + HIL_CRC_SIZE)

/* Message types and their payload lengths (exact: any other length is
 * HIL_ERR_LENGTH). */
#define HIL_MSG_HELLO 1u  /* sim -> unit: abs_io_config_t, opens a run */
#define HIL_MSG_CONFIG 2u /* unit -> sim: abs_init result, parameter-set identity */
#define HIL_MSG_FRAME 3u  /* sim -> unit: abs_frame_t of one control period */
#define HIL_MSG_OUTPUT 4u /* unit -> sim: abs_output_t and the unit's view */
#define HIL_MSG_RESET 5u  /* sim -> unit: abs_init again (FM-36); answered by CONFIG */
#define HIL_MSG_ERROR 6u  /* unit -> sim: the request could not be decoded */
#define HIL_MSG_BYE 7u    /* sim -> unit: end of the run, no answer */
#define HIL_MSG_LAST 7u

#define HIL_LEN_HELLO 14u
#define HIL_LEN_CONFIG 8u
#define HIL_LEN_FRAME 16u
#define HIL_LEN_OUTPUT 20u
#define HIL_LEN_RESET 0u
#define HIL_LEN_ERROR 2u
#define HIL_LEN_BYE 0u

/* Outcomes: codec (1..7), session (8, 12, 13), transport (9..11). */
#define HIL_OK 0
#define HIL_ERR_SHORT 1      /* fewer bytes than a header, or than the header announces */
#define HIL_ERR_MAGIC 2      /* not 'S' 'K': not a frame of this protocol, or out of step */
#define HIL_ERR_VERSION 3    /* another protocol version */
#define HIL_ERR_TYPE 4       /* unknown message type */
#define HIL_ERR_LENGTH 5     /* payload length is not the one of its type */
#define HIL_ERR_OVERSIZE 6   /* payload length above HIL_MAX_PAYLOAD, or bytes after the CRC */
#define HIL_ERR_CRC 7        /* CRC-32 does not match header and payload */
#define HIL_ERR_SEQUENCE 8   /* a reply whose sequence number or period is not the request's */
#define HIL_ERR_TIMEOUT 9    /* no complete frame within timeout_us */
#define HIL_ERR_CLOSED 10    /* the peer closed the connection */
#define HIL_ERR_IO 11        /* the operating system refused a read, write or connect */
#define HIL_ERR_UNEXPECTED 12 /* a valid message of a type not expected here */
#define HIL_ERR_PARAMS 13    /* the unit refused the configuration or has other parameters */
#define HIL_ERR_COUNT 14

/* CONFIG payload: what the unit answers to HELLO and RESET. */
typedef struct hil_config {
    uint16_t init_rc;     /* abs_init result (ABS_PARAM_*), 0 = accepted */
    uint16_t param_count; /* rows of the unit's parameter table */
    uint32_t params_id;   /* CRC-32 of the unit's parameter set (hil_params_id.h) */
} hil_config_t;

/* What the unit reports of its own state after a period, besides the
 * outputs: the trace columns of abs_unit = on (unit_decel, unit_slip, flags). */
typedef struct hil_view {
    int32_t decel_mmps2;
    int32_t ref_mmps;
    int32_t wheel_mmps;
    uint8_t decel_flag;
    uint8_t slip_flag;
    uint8_t modulating;
} hil_view_t;

/* One decoded message; only the payload member of its type is meaningful
 * (the decoder zeroes the others). */
typedef struct hil_msg {
    uint8_t type;
    uint32_t seq;
    uint32_t period;
    abs_io_config_t io;   /* HELLO */
    hil_config_t config;  /* CONFIG */
    abs_frame_t frame;    /* FRAME */
    abs_exec_in_t exec;   /* FRAME: the executive's inputs (SR-23, SR-25) */
    abs_output_t out;     /* OUTPUT */
    hil_view_t view;      /* OUTPUT */
    uint16_t error_code;  /* ERROR: the HIL_ERR_* the unit saw */
} hil_msg_t;

/*@ logic integer hil_le16(uint8_t *b, integer i) = b[i] + 256 * b[i + 1];
    logic integer hil_le32(uint8_t *b, integer i) =
        b[i] + 256 * b[i + 1] + 65536 * b[i + 2] + 16777216 * b[i + 3];
    logic integer hil_s32(integer u) = u <= 2147483647 ? u : u - 4294967296;
    logic integer hil_payload_len(integer type) =
        type == HIL_MSG_HELLO ? HIL_LEN_HELLO : type == HIL_MSG_CONFIG ? HIL_LEN_CONFIG :
        type == HIL_MSG_FRAME ? HIL_LEN_FRAME : type == HIL_MSG_OUTPUT ? HIL_LEN_OUTPUT :
        type == HIL_MSG_ERROR ? HIL_LEN_ERROR : 0;
    predicate hil_header_ok(uint8_t *b) =
        b[0] == HIL_MAGIC0 && b[1] == HIL_MAGIC1 && b[2] == HIL_VERSION &&
        1 <= b[3] <= HIL_MSG_LAST && hil_le16(b, 4) == hil_payload_len(b[3]);
*/

/* Payload length of a message type; -1 for an unknown type. */
/*@ assigns \nothing;
    ensures 1 <= type <= HIL_MSG_LAST ==> \result == hil_payload_len(type);
    ensures !(1 <= type <= HIL_MSG_LAST) ==> \result == -1;
*/
int hil_payload_length(uint32_t type);

/* CRC-32 (reflected polynomial 0xEDB88320, initial and final XOR
 * 0xFFFFFFFF): equal to zlib's crc32(0, p, n), checked by
 * tests/unit/test_io_hil_codec.c. */
/*@ requires n <= 4096 && \valid_read(p + (0 .. n - 1));
    assigns \nothing;
*/
uint32_t hil_crc32(const uint8_t *p, size_t n);

/* Checks the first HIL_HEADER_SIZE bytes and gives the whole frame's size.
 * A stream reader calls it after the header to learn how many bytes follow;
 * the CRC is checked by hil_decode. */
/*@ requires \valid_read(b + (0 .. len - 1)) && \valid(frame_size);
    assigns *frame_size;
    ensures 0 <= \result <= HIL_ERR_OVERSIZE;
    ensures \result == HIL_OK <==> len >= HIL_HEADER_SIZE && hil_header_ok(b);
    ensures \result == HIL_OK ==>
              *frame_size == HIL_HEADER_SIZE + hil_le16(b, 4) + HIL_CRC_SIZE &&
              *frame_size <= HIL_MAX_FRAME;
*/
int hil_header_check(const uint8_t *b, size_t len, size_t *frame_size);

/* Decodes exactly one frame of len bytes (no more: trailing bytes are
 * HIL_ERR_OVERSIZE). HIL_OK and *m filled, or an HIL_ERR_* code (1..7) and
 * *m zeroed. Never reads outside b[0 .. len-1], for any len and bytes. */
/* The byte terms are read at entry (\old): the same values, since only *m
 * is assigned, and the proof needs no frame argument about the stores. */
/*@ requires len <= 65536 && \valid_read(b + (0 .. len - 1)) && \valid(m);
    requires \separated(m, b + (0 .. len - 1));
    assigns *m;
    ensures 0 <= \result <= HIL_ERR_CRC;
    ensures \result == HIL_OK ==> \old(hil_header_ok(b)) &&
              len == HIL_HEADER_SIZE + \old(hil_le16(b, 4)) + HIL_CRC_SIZE;
    ensures decoded_header: \result == HIL_OK ==> m->type == \old(b[3]) && m->seq == \old(hil_le32(b, 6)) &&
              m->period == \old(hil_le32(b, 10));
    ensures \result == HIL_OK && m->type == HIL_MSG_FRAME ==>
              m->frame.brake_pressure_adc == \old(hil_le16(b, 14)) &&
              m->frame.pedal_adc == \old(hil_le16(b, 16)) &&
              m->frame.wheel_pulses == \old(hil_le16(b, 18)) &&
              m->frame.nose_pulses == \old(hil_le16(b, 20)) &&
              m->frame.weight_on_wheels == \old(b[22]) && m->frame.abs_switch == \old(b[23]) &&
              m->frame.pedal_b_adc == \old(hil_le16(b, 24)) &&
              m->exec.elapsed_us == \old(hil_le16(b, 26)) &&
              m->exec.inop_readback == \old(b[28]) && m->exec.faults_readback == \old(b[29]);
    ensures \result == HIL_OK && m->type == HIL_MSG_OUTPUT ==>
              m->out.valve_dac == \old(hil_le16(b, 14)) && m->out.situation == \old(b[16]) &&
              m->out.faults == \old(b[17]) && m->out.antiskid_inop == \old(b[18]) &&
              m->view.decel_flag == \old(b[19]) && m->view.slip_flag == \old(b[20]) &&
              m->view.modulating == \old(b[21]) &&
              m->view.decel_mmps2 == \old(hil_s32(hil_le32(b, 22))) &&
              m->view.ref_mmps == \old(hil_s32(hil_le32(b, 26))) &&
              m->view.wheel_mmps == \old(hil_s32(hil_le32(b, 30)));
    ensures \result == HIL_OK && m->type == HIL_MSG_HELLO ==>
              m->io.period_us == \old(hil_le16(b, 14)) &&
              m->io.wheel_pulses_per_rev == \old(hil_le16(b, 16)) &&
              m->io.wheel_radius_mm == \old(hil_le16(b, 18)) &&
              m->io.nose_pulses_per_rev == \old(hil_le16(b, 20)) &&
              m->io.nose_radius_mm == \old(hil_le16(b, 22)) &&
              m->io.pressure_full_scale_kpa == \old(hil_le16(b, 24)) &&
              m->io.supply_kpa == \old(hil_le16(b, 26));
    ensures \result == HIL_OK && m->type == HIL_MSG_CONFIG ==>
              m->config.init_rc == \old(hil_le16(b, 14)) &&
              m->config.param_count == \old(hil_le16(b, 16)) &&
              m->config.params_id == \old(hil_le32(b, 18));
    ensures \result == HIL_OK && m->type == HIL_MSG_ERROR ==> m->error_code == \old(hil_le16(b, 14));
*/
int hil_decode(const uint8_t *b, size_t len, hil_msg_t *m);

/* Encodes *m (its type's payload) into b[0 .. cap-1]; the frame's size, or
 * 0 when the type is unknown or cap is too small (nothing useful written). */
/*@ requires \valid_read(m) && \valid(b + (0 .. cap - 1)) && \separated(m, b + (0 .. cap - 1));
    assigns b[0 .. cap - 1];
    ensures \result == 0 || \result <= HIL_MAX_FRAME;
*/
size_t hil_encode(const hil_msg_t *m, uint8_t *b, size_t cap);

/* Text for an HIL_* outcome (never NULL). */
/*@ assigns \nothing;
    ensures \valid_read(\result);
*/
const char *hil_error_text(int code);

#endif /* SKIDPROOF_HIL_CODEC_H */
