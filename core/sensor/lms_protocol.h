#pragma once
// SICK LMS 2xx serial protocol constants (LMS 200/211/220/221/291 "Telegram listing"):
// a telegram is STX, address, 16-bit little-endian length of command + data (+ the status
// byte in replies), the command byte, data, and a CRC-16 (lms_crc.h), little-endian.
// The scanner answers a valid request with ACK (0x06) and then a reply telegram whose command
// byte is the request's plus 0x80; a request with a bad CRC is answered with NAK (0x15).
#include <cstddef>
#include <cstdint>

namespace parkmap::lms {

inline constexpr uint8_t kStx = 0x02;
inline constexpr uint8_t kAck = 0x06;
inline constexpr uint8_t kNak = 0x15;
inline constexpr uint8_t kAddressToDevice = 0x00;    // host -> scanner (scanner address 0)
inline constexpr uint8_t kAddressFromDevice = 0x80;  // scanner -> host (address | 0x80)
inline constexpr uint8_t kReplyBit = 0x80;           // reply command = request command | 0x80

// Frame overhead: STX, address, 2 length bytes before the payload, 2 CRC bytes after it.
inline constexpr size_t kHeaderBytes = 4;
inline constexpr size_t kCrcBytes = 2;
// Longest payload an LMS 2xx sends: 0xB0 with 401 values (1 + 2 + 802 + 1 = 806), rounded up.
// The decoder rejects longer length fields at once instead of waiting for bytes that may
// never come.
inline constexpr size_t kMaxPayload = 812;

// Request command bytes (replies are these | 0x80).
inline constexpr uint8_t kCmdSetMode = 0x20;      // operating mode / baud rate
inline constexpr uint8_t kCmdStatus = 0x31;       // status request -> 0xB1
inline constexpr uint8_t kCmdVariant = 0x3B;      // scan angle / resolution -> 0xBB
inline constexpr uint8_t kCmdConfigRead = 0x74;   // read configuration -> 0xF4
inline constexpr uint8_t kCmdConfigWrite = 0x77;  // write configuration -> 0xF7
// Reply-only command: measured values (answer to continuous output, sent unsolicited).
inline constexpr uint8_t kReplyMeasuredValues = 0xB0;

// Data byte of kCmdSetMode.
inline constexpr uint8_t kModeInstallation = 0x00;  // followed by the 8-byte password
inline constexpr uint8_t kModeContinuous = 0x24;    // continuous output of all measured values
inline constexpr uint8_t kModeStop = 0x25;          // monitoring mode, values on request only
inline constexpr uint8_t kModeBaud38400 = 0x40;
inline constexpr uint8_t kModeBaud19200 = 0x41;
inline constexpr uint8_t kModeBaud9600 = 0x42;
inline constexpr uint8_t kModeBaud500k = 0x48;

// The factory password for installation mode.
inline constexpr char kDefaultPassword[] = "SICK_LMS";

// Baud rate of a scanner after power-on.
inline constexpr int kPowerOnBaud = 9600;

}  // namespace parkmap::lms
