#include "core/base/json.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace knot::core {

Json& Json::push(Json v) {
  type_ = Type::Array;
  a_.push_back(std::move(v));
  return a_.back();
}

Json& Json::set(const std::string& key, Json v) {
  type_ = Type::Object;
  for (auto& kv : o_)
    if (kv.first == key) return kv.second = std::move(v);
  o_.emplace_back(key, std::move(v));
  return o_.back().second;
}

Json& Json::operator[](const std::string& key) {
  type_ = Type::Object;
  for (auto& kv : o_)
    if (kv.first == key) return kv.second;
  o_.emplace_back(key, Json());
  return o_.back().second;
}

namespace {
void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}
}  // namespace

void Json::write(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * d), ' ');
  };
  switch (type_) {
    case Type::Null: out += "null"; break;
    case Type::Bool: out += b_ ? "true" : "false"; break;
    case Type::Integer: out += std::to_string(i_); break;
    case Type::Number: {
      // A number that is not finite has no JSON form: writing one is a bug of the caller.
      if (!std::isfinite(d_)) throw std::domain_error("JSON: a number to write is not finite");
      // The shortest text that reads back to the same double.
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, d_ == 0 ? 0.0 : d_);
      out.append(buf, r.ptr);
      break;
    }
    case Type::String: writeString(out, s_); break;
    case Type::Array: {
      // Short arrays of scalars (coordinates) stay on one line.
      bool flat = a_.size() <= 4;
      for (const Json& v : a_) flat = flat && v.type_ != Type::Array && v.type_ != Type::Object;
      out += '[';
      for (std::size_t i = 0; i < a_.size(); ++i) {
        if (i) out += flat || indent < 0 ? ", " : ",";
        if (!flat) newline(depth + 1);
        a_[i].write(out, flat ? -1 : indent, depth + 1);
      }
      if (!flat && !a_.empty()) newline(depth);
      out += ']';
      break;
    }
    case Type::Object: {
      out += '{';
      for (std::size_t i = 0; i < o_.size(); ++i) {
        if (i) out += ',';
        newline(depth + 1);
        writeString(out, o_[i].first);
        out += indent < 0 ? ":" : ": ";
        o_[i].second.write(out, indent, depth + 1);
      }
      if (!o_.empty()) newline(depth);
      out += '}';
      break;
    }
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

}  // namespace knot::core
