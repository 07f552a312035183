#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

namespace qtutor::testing {

// The number of errors valijson finds in an answer key against schemas/answer-key.v1.schema.json
// (QTUTOR_SCHEMA_DIR): 0 for a valid key.
inline std::size_t answer_key_schema_errors(const nlohmann::json& key) {
    std::ifstream in(std::filesystem::path(QTUTOR_SCHEMA_DIR) / "answer-key.v1.schema.json", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const nlohmann::json schema_document = nlohmann::json::parse(text.str());
    valijson::Schema schema;
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_document);
    parser.populateSchema(schema_adapter, schema);
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter key_adapter(key);
    validator.validate(schema, key_adapter, &results);
    return results.numErrors();
}

} // namespace qtutor::testing
