#include "rover_turn_assist/scip/codec.h"

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::scip
{
char checksum(std::string_view bytes)
{
  unsigned sum = 0;
  for (const char c : bytes)
    sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

bool hasValidChecksum(std::string_view line)
{
  if (line.size() < 2)
    return false;
  return checksum(line.substr(0, line.size() - 1)) == line.back();
}

bool hasValidParameterChecksum(std::string_view line, bool lenient)
{
  if (line.size() < 3 || line[line.size() - 2] != ';')
    return false;
  const char sum = line.back();
  if (checksum(line.substr(0, line.size() - 2)) == sum)
    return true;
  return lenient && checksum(line.substr(0, line.size() - 1)) == sum;
}

std::uint32_t decodeValue(std::string_view chars)
{
  if (chars.empty() || chars.size() > 4)
    throw DataError("SCIP value of " + std::to_string(chars.size()) + " characters (1..4 allowed)");
  std::uint32_t v = 0;
  for (const char c : chars)
  {
    if (!isDataChar(c))
      throw DataError("invalid SCIP data character 0x" + std::to_string(static_cast<unsigned char>(c)));
    v = (v << 6) | static_cast<std::uint32_t>(c - 0x30);
  }
  return v;
}

void appendEncoded(std::string& out, std::uint32_t value, int chars)
{
  if (chars < 1 || chars > 4 || (value >> (6 * chars)) != 0)
    throw DataError("value " + std::to_string(value) + " does not fit in " + std::to_string(chars) +
                    " SCIP characters");
  for (int i = chars - 1; i >= 0; --i)
    out.push_back(static_cast<char>(((value >> (6 * i)) & 0x3F) + 0x30));
}

std::string encodeValue(std::uint32_t value, int chars)
{
  std::string s;
  appendEncoded(s, value, chars);
  return s;
}

void appendLineWithChecksum(std::string& out, std::string_view line)
{
  out.append(line);
  out.push_back(checksum(line));
  out.push_back('\n');
}

void appendDataBlocks(std::string& out, std::string_view data)
{
  for (std::size_t pos = 0; pos < data.size(); pos += BLOCK_CHARS)
    appendLineWithChecksum(out, data.substr(pos, BLOCK_CHARS));
}

void decodeValues(std::string_view data, int chars_per_value, std::vector<std::uint32_t>& values)
{
  if (chars_per_value < 1 || chars_per_value > 4)
    throw DataError("unsupported SCIP value width " + std::to_string(chars_per_value));
  const auto width = static_cast<std::size_t>(chars_per_value);
  if (data.size() % width != 0)
    throw DataError("SCIP data of " + std::to_string(data.size()) + " characters is not a multiple of " +
                    std::to_string(width));
  values.resize(data.size() / width);
  const char* p = data.data();
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    // Inline loop instead of decodeValue(): this is the hot path of every scan (bench_scip).
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < width; ++k, ++p)
    {
      if (!isDataChar(*p))
        throw DataError("invalid SCIP data character at offset " + std::to_string(p - data.data()));
      v = (v << 6) | static_cast<std::uint32_t>(*p - 0x30);
    }
    values[i] = v;
  }
}
}  // namespace rover_turn_assist::scip
