#pragma once
/// @file Splits a SCIP byte stream into lines (terminator LF, CR or CR LF, §2.3), with a carry
/// buffer across reads and a length budget so garbage without line breaks cannot grow it.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rover_turn_assist::scip
{
class LineFramer
{
public:
  /// @param max_line_bytes longer lines are cut off and counted in overflows() (a 64-char data
  ///        block line is 65 bytes; VV/II lines are under 64).
  explicit LineFramer(std::size_t max_line_bytes = 512);

  /// Append received bytes; complete lines become available through pop().
  void feed(std::string_view bytes);
  /// Take the oldest complete line (without its terminator) into line. @return false if none.
  bool pop(std::string& line);
  /// Put a line back in front of the queue (a reader that read one line too far).
  void pushFront(std::string line);
  /// @return true if a complete line is waiting.
  bool hasLine() const { return count_ > 0; }
  /// Forget complete lines and the partial line.
  void clear();
  /// Number of lines cut off at max_line_bytes since construction.
  std::size_t overflows() const { return overflows_; }

private:
  void complete();

  std::size_t max_line_bytes_;
  std::string partial_;
  // Complete lines in a ring of reused strings (head_ .. head_ + count_): popping swaps buffers
  // with the caller, so steady-state streaming allocates nothing.
  std::vector<std::string> ring_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  bool last_was_cr_ = false;  // a LF right after a CR ends nothing (CR LF is one terminator)
  bool discarding_ = false;   // inside an over-long line: drop bytes until its terminator
  std::size_t overflows_ = 0;
};
}  // namespace rover_turn_assist::scip
