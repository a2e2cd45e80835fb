// The names core's own parsers use for the public JSON object reader (infosearch/core/json_object_reader.h).
#pragma once

#include "infosearch/core/json_object_reader.h"

namespace infosearch::core::detail {

using core::describeJsonValue;  // json_value_text.h
using core::JsonObjectReader;
using core::kMaxJsonDepth;
using core::NumberRule;
using core::parseErrorMessage;  // json_parse_error.h
using core::parseJsonDocument;

}  // namespace infosearch::core::detail
