#pragma once
// SHA-256 (OpenSSL) as lowercase hex: the name of every file the server
// stores, so identical content is stored once and a name says nothing a
// client chose.
#include <string>
#include <string_view>

namespace semta::server {

std::string sha256_hex(std::string_view data);

// True for exactly 64 lowercase hex digits (a name sha256_hex can produce).
bool is_sha256_hex(std::string_view s);

}  // namespace semta::server
