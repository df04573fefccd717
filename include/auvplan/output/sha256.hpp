// SHA-256 (FIPS 180-4) for the input hashes recorded in every result's provenance.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "auvplan/expected.hpp"

namespace auvplan {

class Sha256 {
 public:
  Sha256() noexcept;
  void update(const void* data, std::size_t size) noexcept;
  void update(std::string_view text) noexcept { update(text.data(), text.size()); }
  // Finishes the hash; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> finish() noexcept;
  // Lower-case hex digest of a finished hash.
  static std::string to_hex(const std::array<std::uint8_t, 32>& digest);

 private:
  void compress(const std::uint8_t* block) noexcept;
  std::array<std::uint32_t, 8> state_{};
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

std::string sha256_hex(std::string_view text);
// Hash of a whole file, read in blocks; file_not_found / file_unreadable naming the path.
Expected<std::string> sha256_file_hex(const std::filesystem::path& path);

}  // namespace auvplan
