/* hil_params_id.c -- see hil_params_id.h. */
#include "hil_params_id.h"

#include "hil_codec.h"

/* Serialized size: the sum of the rows' widths; the largest table row type
 * is uint32_t. */
#define HIL_ID_ROW_SIZE(g, f, t, ...) +sizeof(t)
enum { HIL_ID_BYTES = 0 ABS_PARAM_TABLE(HIL_ID_ROW_SIZE) };
#undef HIL_ID_ROW_SIZE

#define HIL_ID_ROW_COUNT(g, f, t, ...) +1
enum { HIL_ID_ROWS = 0 ABS_PARAM_TABLE(HIL_ID_ROW_COUNT) };
#undef HIL_ID_ROW_COUNT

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
