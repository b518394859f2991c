#pragma once
/// @file SCIP 2.0 byte codec (shared/reference/scip2-urg04lx.md §3-§5): checksums, 6-bit value
/// encodings and 64-character data blocks. Pure functions, no I/O.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rover_turn_assist::scip
{
/// Characters per data block line before the sum character (§5.3).
constexpr std::size_t BLOCK_CHARS = 64;
/// Largest value a 24-bit (4-character) timestamp can hold; the sensor clock wraps after it.
constexpr std::uint32_t TIMESTAMP_MASK = 0xFFFFFF;

/// SCIP sum character of bytes: ((sum of bytes) & 0x3F) + 0x30.
char checksum(std::string_view bytes);

/// @return true if the last character of line is the sum of the characters before it.
/// An empty line or a line of one character has no sum and returns false.
bool hasValidChecksum(std::string_view line);

/// Parameter lines of VV/PP/II (`KEY:value;S`): the sum covers `KEY:value` without the `;`
/// (§3.1). With lenient set, a sum that includes the `;` is accepted too (other models).
bool hasValidParameterChecksum(std::string_view line, bool lenient);

/// @return true if c is a valid data character (0x30..0x6F).
inline bool isDataChar(char c) { return c >= 0x30 && c <= 0x6F; }

/// Decode a 1..4 character value, most significant group first.
/// @throw DataError if a character lies outside 0x30..0x6F or chars is empty or longer than 4.
std::uint32_t decodeValue(std::string_view chars);

/// Append value encoded in chars (2, 3 or 4) characters. @throw DataError if it does not fit.
void appendEncoded(std::string& out, std::uint32_t value, int chars);
/// @return value encoded in chars characters. @throw DataError if it does not fit.
std::string encodeValue(std::uint32_t value, int chars);

/// Append line, its sum character and LF.
void appendLineWithChecksum(std::string& out, std::string_view line);

/// Append data as 64-character blocks, each followed by its sum and LF (the last may be shorter).
void appendDataBlocks(std::string& out, std::string_view data);

/// Decode a concatenated data string (block sums already removed) into values of
/// chars_per_value characters each (2 for GS/MS, 3 for GD/MD).
/// @param[out] values replaced by the decoded values.
/// @throw DataError if the length is not a multiple of chars_per_value or a character is invalid.
void decodeValues(std::string_view data, int chars_per_value, std::vector<std::uint32_t>& values);
}  // namespace rover_turn_assist::scip
