// Parsing a protobuf text-format file that people edit (a library exchange file, the
// service's configuration) with a nesting limit, the first error reported as
// "origin:line:column: message".
//
// Header-only; the includer links protobuf. Thread safety: pure functions.
#pragma once

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>

#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur {

namespace detail {
class FirstTextError : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstTextError(std::string_view origin) : origin_(origin) {}
  void AddError(int line, int column, const std::string& message) override {
    if (first_.empty())
      first_ = origin_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
  }
  const std::string& first() const { return first_; }

 private:
  std::string origin_;
  std::string first_;
};
}  // namespace detail

// `what` names the kind of file in the error when the parser gives no position
// ("origin: not a <what>").
template <class Message>
Result<Message> ParseTextProto(std::string_view text, std::string_view origin, std::string_view what, int max_nesting) {
  google::protobuf::TextFormat::Parser parser;
  detail::FirstTextError errors(origin);
  parser.RecordErrorsTo(&errors);
  parser.SetRecursionLimit(max_nesting);
  google::protobuf::io::ArrayInputStream input(text.data(), static_cast<int>(text.size()));
  Message message;
  if (!parser.Parse(&input, &message))
    return Status::InvalidArgument(errors.first().empty() ? std::string(origin) + ": not a " + std::string(what)
                                                          : errors.first());
  return message;
}

}  // namespace augur
