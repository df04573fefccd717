// Which reader a gridded bathymetry file needs: NetCDF (netCDF-3 classic, 64-bit offset, CDF5,
// netCDF-4/HDF5) or the MEDSLIK-II ASCII `dtm.bath`. Detected from the file's first bytes, so that
// `bathymetry.file` takes either without being told (docs/data.md, "Supported products").
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

enum class BathymetryFileFormat { netcdf, medslik_bath };

// "netcdf" or "medslik_bath", the names the scenario's `bathymetry.format` uses.
std::string_view bathymetry_file_format_name(BathymetryFileFormat format) noexcept;
std::optional<BathymetryFileFormat> bathymetry_file_format_from_name(std::string_view name) noexcept;

// NetCDF when the file starts with a NetCDF signature ("CDF\x01", "CDF\x02", "CDF\x05") or the
// HDF5 one ("\x89HDF\r\n\x1a\n"), or when its first bytes are not text (an HDF5 file with a user
// block, or a damaged file: the NetCDF reader then names the problem); MEDSLIK-II otherwise.
// Errors: file_not_found, file_unreadable (a directory, no permission).
Expected<BathymetryFileFormat> detect_bathymetry_file_format(const std::string& path);

}  // namespace auvplan
