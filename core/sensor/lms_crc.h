#pragma once
// CRC-16 of LMS 2xx telegrams as the SICK telegram listing specifies it: a CCITT-like
// shift register with generator polynomial 0x8005 into which the data enter as overlapping
// byte pairs (previous byte high, current byte low). It covers STX through the last data
// byte and is sent little-endian. Example: the stop telegram 02 00 02 00 20 25 has CRC 0x0835,
// i.e. the bytes 35 08 on the wire.
#include <cstdint>
#include <span>

namespace parkmap::lms {

uint16_t crc16(std::span<const uint8_t> bytes);

}  // namespace parkmap::lms
