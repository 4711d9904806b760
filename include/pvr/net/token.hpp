#pragma once
// The shared secret pvrd and pvrsh both read: a token file only its owner may
// read (mode 0600), by default ~/.pvr/token, created on pvrd's first start.
#include <string>

namespace pvr {

std::string default_token_path();  // $HOME/.pvr/token
// Reads the token; with `create`, makes a new random one (and the directory)
// when the file is missing. Throws InputError for a file others can read or
// write (like ssh), an empty one, or one that cannot be read.
std::string read_token_file(const std::string& path, bool create);
std::string random_hex(std::size_t bytes);  // from /dev/urandom
// Compares in time independent of where the strings first differ.
bool same_secret(const std::string& a, const std::string& b);

}  // namespace pvr
