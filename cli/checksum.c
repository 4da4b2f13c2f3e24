/* SPDX-License-Identifier: MIT */
/* CRC-32 by zlib (see checksum.h). The only file that includes zlib.h. */
#include "checksum.h"

#include <limits.h>
#include <zlib.h>

uint32_t cli_crc32(uint32_t crc, const void *data, size_t n)
{
    const unsigned char *p = data;
    uLong c = crc;
    while (n > 0) { /* zlib takes at most a uInt of bytes at a time */
        uInt part = n > UINT_MAX ? UINT_MAX : (uInt)n;
        c = crc32(c, p, part);
        p += part;
        n -= part;
    }
    return (uint32_t)c;
}
