// Truncation check for netCDF-3 files (CDF-1 classic, CDF-2 64-bit offset, CDF-5).
//
// Why: the netCDF-C library reads the data of a classic file that has been cut short (an
// interrupted download or copy) without any error, returning zeros or fill values for the missing
// bytes; a current field would silently turn into "no current" or "seabed". The classic header
// records where each variable's data begin, so parsing it (format spec: "NetCDF Classic and 64-bit
// Offset Format", Unidata NUG) gives the size the file must have. netCDF-4 (HDF5) files need no
// such check: HDF5 refuses truncated files.
#pragma once

#include <string>

#include "auvplan/expected.hpp"

namespace auvplan::io::detail {

// Ok when `path` is not a netCDF-3 file or is complete; file_format naming the first variable
// whose data lie beyond the end of the file otherwise.
Expected<void> check_classic_file_complete(const std::string& path);

}  // namespace auvplan::io::detail
