#include "server/upload_request.hpp"

#include "core/errors.hpp"

namespace semta::server {

UploadFiles upload_parts(const httplib::Request& request) {
  if (!request.is_multipart_form_data()) throw InputError(kUploadBodyExpected);
  UploadFiles files;
  for (const auto& [field, part] : request.files) {
    if (files.count(field)) throw InputError("part " + field.substr(0, 64) + " appears twice");
    files[field] = part.content;
  }
  return files;
}

}  // namespace semta::server
