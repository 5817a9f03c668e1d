#pragma once
// `pneumap query` output: a query result as CSV (RFC 4180), an aligned
// text table, or JSON (an array of objects; NULL as null).

#include <string>

#include "db/database.hpp"

namespace pneumap {

enum class QueryFormat { csv, table, json };

std::string format_query(const QueryResult& r, QueryFormat format);

}  // namespace pneumap
