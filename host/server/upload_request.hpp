#pragma once
// The parts of one unit's upload request (multipart/form-data, one part per
// file of server/unit_upload.hpp), as the upload route and the upload fuzz
// target both take them from httplib's parsed request.
#include "server/unit_upload.hpp"
// After unit_upload.hpp (Eigen): see server/http_router.hpp.
#include <httplib.h>

namespace semta::server {

inline constexpr const char* kUploadBodyExpected =
    "body: expected multipart/form-data with the parts scenario.toml, units.csv, truth.csv, frames.csv, "
    "measurements.csv, tracks.csv";

// The parts by field name. InputError when the body is not multipart or a
// part appears twice; what the parts hold is parse_upload's to check.
UploadFiles upload_parts(const httplib::Request& request);

}  // namespace semta::server
