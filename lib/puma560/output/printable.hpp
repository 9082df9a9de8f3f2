// Text from the outside (a file name, an argument) made safe to echo in a message: a control
// character in it would otherwise move the cursor, clear the screen or forge a line of the
// terminal or of a log.
#pragma once

#include <string>
#include <string_view>

namespace puma {

// `s` with every control character (bytes 0x00-0x1F and 0x7F: newline, tab, escape, ...) as
// \xNN, e.g. "a\nb" -> "a\x0ab"; other bytes, UTF-8 included, are kept.
std::string printable(std::string_view s);

// A whole message: like printable, but its own line breaks ('\n') are kept. The last line of
// defence where a message is printed; a path or an argument inside a message is escaped with
// printable where the message is built, so that a newline in it cannot forge a line either.
std::string printable_message(std::string_view s);

}  // namespace puma
