/* hil_params_id.c -- see hil_params_id.h. */
#include "hil_params_id.h"

#include "hil_codec.h"

/* Serialized size and row count from the table: structs of byte arrays
 * (no padding between uint8_t members), one member per row. */
#define HIL_ID_ROW_BYTES(g, f, t, ...) uint8_t f[sizeof(t)];
#define HIL_ID_ROW_ONE(g, f, t, ...) uint8_t f;
struct hil_id_bytes { ABS_PARAM_TABLE(HIL_ID_ROW_BYTES) };
struct hil_id_rows { ABS_PARAM_TABLE(HIL_ID_ROW_ONE) };
#undef HIL_ID_ROW_BYTES
#undef HIL_ID_ROW_ONE
enum { HIL_ID_BYTES = sizeof(struct hil_id_bytes), HIL_ID_ROWS = sizeof(struct hil_id_rows) };

static size_t put_le(uint8_t *b, size_t at, uint32_t v, size_t width)
{
    for (size_t i = 0; i < width; i++) {
        b[at + i] = (uint8_t)((v >> (8u * i)) & 0xFFu);
    }
    return at + width;
}

uint16_t hil_param_count(void)
{
    return (uint16_t)HIL_ID_ROWS;
}

uint32_t hil_params_id(const abs_params_t *p)
{
    uint8_t b[HIL_ID_BYTES];
    size_t at = 0;
#define HIL_ID_ROW_PUT(g, f, t, ...) at = put_le(b, at, (uint32_t)p->f, sizeof(t));
    ABS_PARAM_TABLE(HIL_ID_ROW_PUT)
#undef HIL_ID_ROW_PUT
    return hil_crc32(b, at);
}
