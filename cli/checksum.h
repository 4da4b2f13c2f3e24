/* SPDX-License-Identifier: MIT */
/* The CLI's one contact with zlib: CRC-32 (ISO 3309 / ITU-T V.42, the
 * polynomial of gzip and PNG) of the bytes a file holds, to tell an intact
 * file from a damaged one (the sweep's chunk files, sweep_store.h). */
#ifndef LF_CHECKSUM_H
#define LF_CHECKSUM_H

#include <stddef.h>
#include <stdint.h>

/* The CRC-32 of @p n bytes at @p data continuing @p crc (0 to start). */
uint32_t cli_crc32(uint32_t crc, const void *data, size_t n);

#endif
