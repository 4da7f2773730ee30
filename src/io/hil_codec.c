/* hil_codec.c -- see hil_codec.h and docs/protocol.md. */
#include "hil_codec.h"

/* The CRC-32 table of the reflected polynomial 0xEDB88320 (zlib's):
 * t[n] = n shifted right 8 times, XOR 0xEDB88320 whenever a 1 falls out.
 * A literal rather than computed at start-up: no state, nothing to
 * initialise, and WP sees constant values. */
static const uint32_t crc_table[256] = {
    0x00000000u, 0x77073096u, 0xEE0E612Cu, 0x990951BAu, 0x076DC419u, 0x706AF48Fu,
    0xE963A535u, 0x9E6495A3u, 0x0EDB8832u, 0x79DCB8A4u, 0xE0D5E91Eu, 0x97D2D988u,
    0x09B64C2Bu, 0x7EB17CBDu, 0xE7B82D07u, 0x90BF1D91u, 0x1DB71064u, 0x6AB020F2u,
    0xF3B97148u, 0x84BE41DEu, 0x1ADAD47Du, 0x6DDDE4EBu, 0xF4D4B551u, 0x83D385C7u,
    0x136C9856u, 0x646BA8C0u, 0xFD62F97Au, 0x8A65C9ECu, 0x14015C4Fu, 0x63066CD9u,
    0xFA0F3D63u, 0x8D080DF5u, 0x3B6E20C8u, 0x4C69105Eu, 0xD56041E4u, 0xA2677172u,
    0x3C03E4D1u, 0x4B04D447u, 0xD20D85FDu, 0xA50AB56Bu, 0x35B5A8FAu, 0x42B2986Cu,
    0xDBBBC9D6u, 0xACBCF940u, 0x32D86CE3u, 0x45DF5C75u, 0xDCD60DCFu, 0xABD13D59u,
    0x26D930ACu, 0x51DE003Au, 0xC8D75180u, 0xBFD06116u, 0x21B4F4B5u, 0x56B3C423u,
    0xCFBA9599u, 0xB8BDA50Fu, 0x2802B89Eu, 0x5F058808u, 0xC60CD9B2u, 0xB10BE924u,
    0x2F6F7C87u, 0x58684C11u, 0xC1611DABu, 0xB6662D3Du, 0x76DC4190u, 0x01DB7106u,
    0x98D220BCu, 0xEFD5102Au, 0x71B18589u, 0x06B6B51Fu, 0x9FBFE4A5u, 0xE8B8D433u,
    0x7807C9A2u, 0x0F00F934u, 0x9609A88Eu, 0xE10E9818u, 0x7F6A0DBBu, 0x086D3D2Du,
    0x91646C97u, 0xE6635C01u, 0x6B6B51F4u, 0x1C6C6162u, 0x856530D8u, 0xF262004Eu,
    0x6C0695EDu, 0x1B01A57Bu, 0x8208F4C1u, 0xF50FC457u, 0x65B0D9C6u, 0x12B7E950u,
    0x8BBEB8EAu, 0xFCB9887Cu, 0x62DD1DDFu, 0x15DA2D49u, 0x8CD37CF3u, 0xFBD44C65u,
    0x4DB26158u, 0x3AB551CEu, 0xA3BC0074u, 0xD4BB30E2u, 0x4ADFA541u, 0x3DD895D7u,
    0xA4D1C46Du, 0xD3D6F4FBu, 0x4369E96Au, 0x346ED9FCu, 0xAD678846u, 0xDA60B8D0u,
    0x44042D73u, 0x33031DE5u, 0xAA0A4C5Fu, 0xDD0D7CC9u, 0x5005713Cu, 0x270241AAu,
    0xBE0B1010u, 0xC90C2086u, 0x5768B525u, 0x206F85B3u, 0xB966D409u, 0xCE61E49Fu,
    0x5EDEF90Eu, 0x29D9C998u, 0xB0D09822u, 0xC7D7A8B4u, 0x59B33D17u, 0x2EB40D81u,
    0xB7BD5C3Bu, 0xC0BA6CADu, 0xEDB88320u, 0x9ABFB3B6u, 0x03B6E20Cu, 0x74B1D29Au,
    0xEAD54739u, 0x9DD277AFu, 0x04DB2615u, 0x73DC1683u, 0xE3630B12u, 0x94643B84u,
    0x0D6D6A3Eu, 0x7A6A5AA8u, 0xE40ECF0Bu, 0x9309FF9Du, 0x0A00AE27u, 0x7D079EB1u,
    0xF00F9344u, 0x8708A3D2u, 0x1E01F268u, 0x6906C2FEu, 0xF762575Du, 0x806567CBu,
    0x196C3671u, 0x6E6B06E7u, 0xFED41B76u, 0x89D32BE0u, 0x10DA7A5Au, 0x67DD4ACCu,
    0xF9B9DF6Fu, 0x8EBEEFF9u, 0x17B7BE43u, 0x60B08ED5u, 0xD6D6A3E8u, 0xA1D1937Eu,
    0x38D8C2C4u, 0x4FDFF252u, 0xD1BB67F1u, 0xA6BC5767u, 0x3FB506DDu, 0x48B2364Bu,
    0xD80D2BDAu, 0xAF0A1B4Cu, 0x36034AF6u, 0x41047A60u, 0xDF60EFC3u, 0xA867DF55u,
    0x316E8EEFu, 0x4669BE79u, 0xCB61B38Cu, 0xBC66831Au, 0x256FD2A0u, 0x5268E236u,
    0xCC0C7795u, 0xBB0B4703u, 0x220216B9u, 0x5505262Fu, 0xC5BA3BBEu, 0xB2BD0B28u,
    0x2BB45A92u, 0x5CB36A04u, 0xC2D7FFA7u, 0xB5D0CF31u, 0x2CD99E8Bu, 0x5BDEAE1Du,
    0x9B64C2B0u, 0xEC63F226u, 0x756AA39Cu, 0x026D930Au, 0x9C0906A9u, 0xEB0E363Fu,
    0x72076785u, 0x05005713u, 0x95BF4A82u, 0xE2B87A14u, 0x7BB12BAEu, 0x0CB61B38u,
    0x92D28E9Bu, 0xE5D5BE0Du, 0x7CDCEFB7u, 0x0BDBDF21u, 0x86D3D2D4u, 0xF1D4E242u,
    0x68DDB3F8u, 0x1FDA836Eu, 0x81BE16CDu, 0xF6B9265Bu, 0x6FB077E1u, 0x18B74777u,
    0x88085AE6u, 0xFF0F6A70u, 0x66063BCAu, 0x11010B5Cu, 0x8F659EFFu, 0xF862AE69u,
    0x616BFFD3u, 0x166CCF45u, 0xA00AE278u, 0xD70DD2EEu, 0x4E048354u, 0x3903B3C2u,
    0xA7672661u, 0xD06016F7u, 0x4969474Du, 0x3E6E77DBu, 0xAED16A4Au, 0xD9D65ADCu,
    0x40DF0B66u, 0x37D83BF0u, 0xA9BCAE53u, 0xDEBB9EC5u, 0x47B2CF7Fu, 0x30B5FFE9u,
    0xBDBDF21Cu, 0xCABAC28Au, 0x53B39330u, 0x24B4A3A6u, 0xBAD03605u, 0xCDD70693u,
    0x54DE5729u, 0x23D967BFu, 0xB3667A2Eu, 0xC4614AB8u, 0x5D681B02u, 0x2A6F2B94u,
    0xB40BBE37u, 0xC30C8EA1u, 0x5A05DF1Bu, 0x2D02EF8Du,
};

int hil_payload_length(uint32_t type)
{
    switch (type) {
    case HIL_MSG_HELLO: return (int)HIL_LEN_HELLO;
    case HIL_MSG_CONFIG: return (int)HIL_LEN_CONFIG;
    case HIL_MSG_FRAME: return (int)HIL_LEN_FRAME;
    case HIL_MSG_OUTPUT: return (int)HIL_LEN_OUTPUT;
    case HIL_MSG_RESET: return (int)HIL_LEN_RESET;
    case HIL_MSG_ERROR: return (int)HIL_LEN_ERROR;
    case HIL_MSG_BYE: return (int)HIL_LEN_BYE;
    default: return -1;
    }
}

uint32_t hil_crc32(const uint8_t *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    /*@ loop invariant 0 <= i <= n;
        loop assigns i, c;
        loop variant n - i;
    */
    for (size_t i = 0; i < n; i++) {
        c = crc_table[(c ^ p[i]) % 256u] ^ (c / 256u); /* = (c ^ p) & 0xFF, c >> 8 */
    }
    return c ^ 0xFFFFFFFFu;
}

/* Arithmetic rather than shifts and ORs, here and below: the same values,
 * and linear arithmetic is what the provers are good at. i is bounded so
 * that i + 1 .. i + 3 cannot wrap (validity alone does not say so); every
 * caller passes an offset inside a frame of at most HIL_MAX_FRAME bytes. */
/*@ requires i <= 65536 && \valid_read(b + (i .. i + 1));
    assigns \nothing;
    ensures \result == hil_le16((uint8_t *)b, i);
*/
static uint16_t get16(const uint8_t *b, size_t i)
{
    return (uint16_t)(b[i] + 256u * b[i + 1]);
}

/*@ requires i <= 65536 && \valid_read(b + (i .. i + 3));
    assigns \nothing;
    ensures \result == hil_le32((uint8_t *)b, i);
*/
static uint32_t get32(const uint8_t *b, size_t i)
{
    return (uint32_t)b[i] + 256u * b[i + 1] + 65536u * b[i + 2] + 16777216u * b[i + 3];
}

/* Two's complement without an implementation-defined conversion. */
/*@ assigns \nothing;
    ensures \result == hil_s32(u);
*/
static int32_t to_s32(uint32_t u)
{
    if (u <= 0x7FFFFFFFu) {
        return (int32_t)u;
    }
    return -(int32_t)(0xFFFFFFFFu - u) - 1;
}

/*@ requires i <= 65536 && \valid(b + (i .. i + 1));
    assigns b[i .. i + 1];
*/
static void put16(uint8_t *b, size_t i, uint16_t v)
{
    b[i] = (uint8_t)(v % 256u);
    b[i + 1] = (uint8_t)(v / 256u);
}

/*@ requires i <= 65536 && \valid(b + (i .. i + 3));
    assigns b[i .. i + 3];
*/
static void put32(uint8_t *b, size_t i, uint32_t v)
{
    b[i] = (uint8_t)(v % 256u);
    b[i + 1] = (uint8_t)(v / 256u % 256u);
    b[i + 2] = (uint8_t)(v / 65536u % 256u);
    b[i + 3] = (uint8_t)(v / 16777216u);
}

/* The signed view fields travel as their two's complement bits. */
/*@ assigns \nothing; */
static uint32_t from_s32(int32_t v)
{
    return v >= 0 ? (uint32_t)v : 0xFFFFFFFFu - (uint32_t)(-(v + 1));
}

int hil_header_check(const uint8_t *b, size_t len, size_t *frame_size)
{
    if (len < HIL_HEADER_SIZE) {
        return HIL_ERR_SHORT;
    }
    if (b[0] != HIL_MAGIC0 || b[1] != HIL_MAGIC1) {
        return HIL_ERR_MAGIC;
    }
    if (b[2] != HIL_VERSION) {
        return HIL_ERR_VERSION;
    }
    int want = hil_payload_length(b[3]);
    if (want < 0) {
        return HIL_ERR_TYPE;
    }
    uint16_t n = get16(b, 4);
    if (n > HIL_MAX_PAYLOAD) {
        return HIL_ERR_OVERSIZE;
    }
    if (n != (uint16_t)want) {
        return HIL_ERR_LENGTH;
    }
    *frame_size = HIL_HEADER_SIZE + (size_t)n + HIL_CRC_SIZE;
    return HIL_OK;
}

/* Header, size and CRC of a whole frame; reads only. */
/*@ requires len <= 65536 && \valid_read(b + (0 .. len - 1));
    assigns \nothing;
    ensures 0 <= \result <= HIL_ERR_CRC;
    ensures \result == HIL_OK ==> len >= HIL_HEADER_SIZE && hil_header_ok(b) &&
              len == HIL_HEADER_SIZE + hil_le16(b, 4) + HIL_CRC_SIZE;
*/
static int check_frame(const uint8_t *b, size_t len)
{
    size_t size = 0;
    int rc = hil_header_check(b, len, &size);
    if (rc != HIL_OK) {
        return rc;
    }
    if (len < size) {
        return HIL_ERR_SHORT;
    }
    if (len > size) {
        return HIL_ERR_OVERSIZE;
    }
    const size_t body = size - HIL_CRC_SIZE;
    if (hil_crc32(b, body) != get32(b, body)) {
        return HIL_ERR_CRC;
    }
    return HIL_OK;
}

/* One helper per payload type, returning its member by value: the
 * message is then built in a local record (no memory of its own in WP's
 * model, so no argument that a store missed the frame bytes or another
 * field) and stored once. With every field stored through the message in
 * one function, the provers timed out on the field equalities (31 goals
 * at 20 s): a uint8_t field shares WP's memory chunk with the bytes. */
/*@ requires \valid_read(b + (0 .. HIL_HEADER_SIZE + HIL_LEN_HELLO - 1));
    assigns \nothing;
    ensures \result.period_us == hil_le16((uint8_t *)b, 14) &&
            \result.wheel_pulses_per_rev == hil_le16((uint8_t *)b, 16) &&
            \result.wheel_radius_mm == hil_le16((uint8_t *)b, 18) &&
            \result.nose_pulses_per_rev == hil_le16((uint8_t *)b, 20) &&
            \result.nose_radius_mm == hil_le16((uint8_t *)b, 22) &&
            \result.pressure_full_scale_kpa == hil_le16((uint8_t *)b, 24) &&
            \result.supply_kpa == hil_le16((uint8_t *)b, 26);
*/
static abs_io_config_t decode_hello(const uint8_t *b)
{
    const size_t p = HIL_HEADER_SIZE;
    abs_io_config_t io;
    io.period_us = get16(b, p);
    io.wheel_pulses_per_rev = get16(b, p + 2);
    io.wheel_radius_mm = get16(b, p + 4);
    io.nose_pulses_per_rev = get16(b, p + 6);
    io.nose_radius_mm = get16(b, p + 8);
    io.pressure_full_scale_kpa = get16(b, p + 10);
    io.supply_kpa = get16(b, p + 12);
    return io;
}

/*@ requires \valid_read(b + (0 .. HIL_HEADER_SIZE + HIL_LEN_CONFIG - 1));
    assigns \nothing;
    ensures \result.init_rc == hil_le16((uint8_t *)b, 14) &&
            \result.param_count == hil_le16((uint8_t *)b, 16) &&
            \result.params_id == hil_le32((uint8_t *)b, 18);
*/
static hil_config_t decode_config(const uint8_t *b)
{
    const size_t p = HIL_HEADER_SIZE;
    hil_config_t c;
    c.init_rc = get16(b, p);
    c.param_count = get16(b, p + 2);
    c.params_id = get32(b, p + 4);
    return c;
}

/*@ requires \valid_read(b + (0 .. HIL_HEADER_SIZE + HIL_LEN_FRAME - 1));
    assigns \nothing;
    ensures \result.brake_pressure_adc == hil_le16((uint8_t *)b, 14) &&
            \result.pedal_adc == hil_le16((uint8_t *)b, 16) &&
            \result.wheel_pulses == hil_le16((uint8_t *)b, 18) &&
            \result.nose_pulses == hil_le16((uint8_t *)b, 20) &&
            \result.weight_on_wheels == b[22] && \result.abs_switch == b[23] &&
            \result.pedal_b_adc == hil_le16((uint8_t *)b, 24);
*/
static abs_frame_t decode_frame(const uint8_t *b)
{
    const size_t p = HIL_HEADER_SIZE;
    abs_frame_t f;
    f.brake_pressure_adc = get16(b, p);
    f.pedal_adc = get16(b, p + 2);
    f.wheel_pulses = get16(b, p + 4);
    f.nose_pulses = get16(b, p + 6);
    f.weight_on_wheels = b[p + 8];
    f.abs_switch = b[p + 9];
    f.pedal_b_adc = get16(b, p + 10);
    return f;
}

/*@ requires \valid_read(b + (0 .. HIL_HEADER_SIZE + HIL_LEN_FRAME - 1));
    assigns \nothing;
    ensures \result.elapsed_us == hil_le16((uint8_t *)b, 26) &&
            \result.inop_readback == b[28] && \result.faults_readback == b[29];
*/
static abs_exec_in_t decode_exec(const uint8_t *b)
{
    const size_t p = HIL_HEADER_SIZE;
    abs_exec_in_t x;
    x.elapsed_us = get16(b, p + 12);
    x.inop_readback = b[p + 14];
    x.faults_readback = b[p + 15];
    return x;
}

/*@ requires \valid_read(b + (0 .. HIL_HEADER_SIZE + HIL_LEN_OUTPUT - 1));
    assigns \nothing;
    ensures \result.valve_dac == hil_le16((uint8_t *)b, 14) && \result.situation == b[16] &&
            \result.faults == b[17] && \result.antiskid_inop == b[18];
*/
static abs_output_t decode_output(const uint8_t *b)
{
    const size_t p = HIL_HEADER_SIZE;
    abs_output_t o;
    o.valve_dac = get16(b, p);
    o.situation = b[p + 2];
    o.faults = b[p + 3];
    o.antiskid_inop = b[p + 4];
    return o;
}

/*@ requires \valid_read(b + (0 .. HIL_HEADER_SIZE + HIL_LEN_OUTPUT - 1));
    assigns \nothing;
    ensures \result.decel_flag == b[19] && \result.slip_flag == b[20] &&
            \result.modulating == b[21] &&
            \result.decel_mmps2 == hil_s32(hil_le32((uint8_t *)b, 22)) &&
            \result.ref_mmps == hil_s32(hil_le32((uint8_t *)b, 26)) &&
            \result.wheel_mmps == hil_s32(hil_le32((uint8_t *)b, 30));
*/
static hil_view_t decode_view(const uint8_t *b)
{
    const size_t p = HIL_HEADER_SIZE;
    hil_view_t v;
    v.decel_flag = b[p + 5];
    v.slip_flag = b[p + 6];
    v.modulating = b[p + 7];
    v.decel_mmps2 = to_s32(get32(b, p + 8));
    v.ref_mmps = to_s32(get32(b, p + 12));
    v.wheel_mmps = to_s32(get32(b, p + 16));
    return v;
}

/* The message stored field by field from a record: a store of the whole
 * struct is, in WP's model, a havoc of its memory constrained by a load
 * equal to the record, which the provers did not unfold (they timed out
 * on every field equality after it); a scalar store per field gives each
 * equality a read over distinct field addresses, which Qed settles. */
/*@ requires \valid(m);
    assigns *m;
    ensures m->type == d.type && m->seq == d.seq && m->period == d.period && m->error_code == d.error_code;
    ensures m->io.period_us == d.io.period_us && m->io.wheel_pulses_per_rev == d.io.wheel_pulses_per_rev && m->io.wheel_radius_mm == d.io.wheel_radius_mm && m->io.nose_pulses_per_rev == d.io.nose_pulses_per_rev && m->io.nose_radius_mm == d.io.nose_radius_mm && m->io.pressure_full_scale_kpa == d.io.pressure_full_scale_kpa && m->io.supply_kpa == d.io.supply_kpa;
    ensures m->config.init_rc == d.config.init_rc && m->config.param_count == d.config.param_count && m->config.params_id == d.config.params_id;
    ensures m->frame.brake_pressure_adc == d.frame.brake_pressure_adc && m->frame.pedal_adc == d.frame.pedal_adc && m->frame.wheel_pulses == d.frame.wheel_pulses && m->frame.nose_pulses == d.frame.nose_pulses && m->frame.weight_on_wheels == d.frame.weight_on_wheels && m->frame.abs_switch == d.frame.abs_switch && m->frame.pedal_b_adc == d.frame.pedal_b_adc;
    ensures m->exec.elapsed_us == d.exec.elapsed_us && m->exec.inop_readback == d.exec.inop_readback && m->exec.faults_readback == d.exec.faults_readback;
    ensures m->out.valve_dac == d.out.valve_dac && m->out.situation == d.out.situation && m->out.faults == d.out.faults && m->out.antiskid_inop == d.out.antiskid_inop;
    ensures m->view.decel_mmps2 == d.view.decel_mmps2 && m->view.ref_mmps == d.view.ref_mmps && m->view.wheel_mmps == d.view.wheel_mmps && m->view.decel_flag == d.view.decel_flag && m->view.slip_flag == d.view.slip_flag && m->view.modulating == d.view.modulating;
*/
static void store_msg(hil_msg_t *m, hil_msg_t d)
{
    m->type = d.type;
    m->seq = d.seq;
    m->period = d.period;
    m->error_code = d.error_code;
    m->io.period_us = d.io.period_us;
    m->io.wheel_pulses_per_rev = d.io.wheel_pulses_per_rev;
    m->io.wheel_radius_mm = d.io.wheel_radius_mm;
    m->io.nose_pulses_per_rev = d.io.nose_pulses_per_rev;
    m->io.nose_radius_mm = d.io.nose_radius_mm;
    m->io.pressure_full_scale_kpa = d.io.pressure_full_scale_kpa;
    m->io.supply_kpa = d.io.supply_kpa;
    m->config.init_rc = d.config.init_rc;
    m->config.param_count = d.config.param_count;
    m->config.params_id = d.config.params_id;
    m->frame.brake_pressure_adc = d.frame.brake_pressure_adc;
    m->frame.pedal_adc = d.frame.pedal_adc;
    m->frame.wheel_pulses = d.frame.wheel_pulses;
    m->frame.nose_pulses = d.frame.nose_pulses;
    m->frame.weight_on_wheels = d.frame.weight_on_wheels;
    m->frame.abs_switch = d.frame.abs_switch;
    m->frame.pedal_b_adc = d.frame.pedal_b_adc;
    m->exec.elapsed_us = d.exec.elapsed_us;
    m->exec.inop_readback = d.exec.inop_readback;
    m->exec.faults_readback = d.exec.faults_readback;
    m->out.valve_dac = d.out.valve_dac;
    m->out.situation = d.out.situation;
    m->out.faults = d.out.faults;
    m->out.antiskid_inop = d.out.antiskid_inop;
    m->view.decel_mmps2 = d.view.decel_mmps2;
    m->view.ref_mmps = d.view.ref_mmps;
    m->view.wheel_mmps = d.view.wheel_mmps;
    m->view.decel_flag = d.view.decel_flag;
    m->view.slip_flag = d.view.slip_flag;
    m->view.modulating = d.view.modulating;
}

/* Nothing is stored before the checks; the message is built in a local
 * record from the header and its type's helper, and stored once. */
int hil_decode(const uint8_t *b, size_t len, hil_msg_t *m)
{
    static const hil_msg_t zero;
    const int rc = check_frame(b, len);
    if (rc != HIL_OK) {
        store_msg(m, zero);
        return rc;
    }
    hil_msg_t d = zero;
    d.type = b[3];
    d.seq = get32(b, 6);
    d.period = get32(b, 10);
    if (d.type == HIL_MSG_HELLO) {
        d.io = decode_hello(b);
    } else if (d.type == HIL_MSG_CONFIG) {
        d.config = decode_config(b);
    } else if (d.type == HIL_MSG_FRAME) {
        d.frame = decode_frame(b);
        d.exec = decode_exec(b);
    } else if (d.type == HIL_MSG_OUTPUT) {
        d.out = decode_output(b);
        d.view = decode_view(b);
    } else if (d.type == HIL_MSG_ERROR) {
        d.error_code = get16(b, HIL_HEADER_SIZE);
    }
    /* RESET, BYE: no payload */
    store_msg(m, d);
    return HIL_OK;
}

size_t hil_encode(const hil_msg_t *m, uint8_t *b, size_t cap)
{
    int n = hil_payload_length(m->type);
    if (n < 0 || cap < HIL_HEADER_SIZE + (size_t)n + HIL_CRC_SIZE) {
        return 0;
    }
    const size_t p = HIL_HEADER_SIZE;
    b[0] = HIL_MAGIC0;
    b[1] = HIL_MAGIC1;
    b[2] = HIL_VERSION;
    b[3] = m->type;
    put16(b, 4, (uint16_t)n);
    put32(b, 6, m->seq);
    put32(b, 10, m->period);
    switch (m->type) {
    case HIL_MSG_HELLO:
        put16(b, p, m->io.period_us);
        put16(b, p + 2, m->io.wheel_pulses_per_rev);
        put16(b, p + 4, m->io.wheel_radius_mm);
        put16(b, p + 6, m->io.nose_pulses_per_rev);
        put16(b, p + 8, m->io.nose_radius_mm);
        put16(b, p + 10, m->io.pressure_full_scale_kpa);
        put16(b, p + 12, m->io.supply_kpa);
        break;
    case HIL_MSG_CONFIG:
        put16(b, p, m->config.init_rc);
        put16(b, p + 2, m->config.param_count);
        put32(b, p + 4, m->config.params_id);
        break;
    case HIL_MSG_FRAME:
        put16(b, p, m->frame.brake_pressure_adc);
        put16(b, p + 2, m->frame.pedal_adc);
        put16(b, p + 4, m->frame.wheel_pulses);
        put16(b, p + 6, m->frame.nose_pulses);
        b[p + 8] = m->frame.weight_on_wheels;
        b[p + 9] = m->frame.abs_switch;
        put16(b, p + 10, m->frame.pedal_b_adc);
        put16(b, p + 12, m->exec.elapsed_us);
        b[p + 14] = m->exec.inop_readback;
        b[p + 15] = m->exec.faults_readback;
        break;
    case HIL_MSG_OUTPUT:
        put16(b, p, m->out.valve_dac);
        b[p + 2] = m->out.situation;
        b[p + 3] = m->out.faults;
        b[p + 4] = m->out.antiskid_inop;
        b[p + 5] = m->view.decel_flag;
        b[p + 6] = m->view.slip_flag;
        b[p + 7] = m->view.modulating;
        put32(b, p + 8, from_s32(m->view.decel_mmps2));
        put32(b, p + 12, from_s32(m->view.ref_mmps));
        put32(b, p + 16, from_s32(m->view.wheel_mmps));
        break;
    case HIL_MSG_ERROR:
        put16(b, p, m->error_code);
        break;
    default: /* RESET, BYE: no payload */
        break;
    }
    const size_t body = HIL_HEADER_SIZE + (size_t)n;
    put32(b, body, hil_crc32(b, body));
    return body + HIL_CRC_SIZE;
}

const char *hil_error_text(int code)
{
    static const char *const text[HIL_ERR_COUNT] = {
        "ok",
        "short frame (fewer bytes than the header or its length announce)",
        "bad magic (not a frame of this protocol, or the stream is out of step)",
        "unsupported protocol version",
        "unknown message type",
        "payload length does not match the message type",
        "oversized frame (payload length above the maximum, or bytes after the CRC)",
        "CRC-32 mismatch",
        "reply out of sequence (sequence number or period is not the request's)",
        "timeout waiting for the peer",
        "connection closed by the peer",
        "operating-system I/O error",
        "unexpected message type",
        "unit refused the configuration or runs another parameter set",
    };
    if (code < 0 || code >= HIL_ERR_COUNT) {
        return "unknown HIL outcome";
    }
    return text[code];
}
