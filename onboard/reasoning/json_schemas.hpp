#pragma once
// The JSON schema of each prompt type's reply, for structured output
// (response_format {type: "json_schema", json_schema: {name, schema, strict}}).
// Built per request so that the offered sets become enums: explore_area_id in
// candidate_ids, area ids, photo indices, team ids. The schema narrows what a
// constrained decoder may emit; reply_validator stays the authority.
#include <string>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

// A schema name (letters, digits, underscore): "dvlc_" + the prompt file stem.
std::string response_schema_name(PromptType t);
// The schema object (draft 2020-12 subset that vLLM, llama.cpp and hosted
// services accept: type, properties, required, additionalProperties, enum,
// anyOf, items, minItems, maxItems, minimum, maxLength).
Json response_schema(const ReasonerRequest& request);

}  // namespace dvlc::onboard
