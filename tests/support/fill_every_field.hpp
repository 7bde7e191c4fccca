#pragma once
// Sets every field of a protobuf message, recursively, to a distinct non-default value (repeated
// fields get two elements), found by reflection: a conversion that drops or swaps any field,
// including one added to the schema later, changes the message.
#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>
#include <google/protobuf/message.h>

#include <set>
#include <string>

namespace momentum::test {

// Fields named in `skip` (full names, e.g. "momentum.plan.Plan.task") are left unset.
inline void fillEveryField(google::protobuf::Message* message, const std::set<std::string>& skip, int& counter) {
  using google::protobuf::FieldDescriptor;
  const auto* descriptor = message->GetDescriptor();
  const auto* reflection = message->GetReflection();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    if (skip.count(field->full_name()) || field->options().deprecated()) continue;
    const int copies = field->is_repeated() ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
      const int v = ++counter;
      const bool repeated = field->is_repeated();
      switch (field->cpp_type()) {
        case FieldDescriptor::CPPTYPE_DOUBLE:
          repeated ? reflection->AddDouble(message, field, 0.25 * v) : reflection->SetDouble(message, field, 0.25 * v);
          break;
        case FieldDescriptor::CPPTYPE_FLOAT:
          repeated ? reflection->AddFloat(message, field, 0.25f * static_cast<float>(v))
                   : reflection->SetFloat(message, field, 0.25f * static_cast<float>(v));
          break;
        case FieldDescriptor::CPPTYPE_INT32:
          repeated ? reflection->AddInt32(message, field, v) : reflection->SetInt32(message, field, v);
          break;
        case FieldDescriptor::CPPTYPE_INT64:
          repeated ? reflection->AddInt64(message, field, v) : reflection->SetInt64(message, field, v);
          break;
        case FieldDescriptor::CPPTYPE_UINT32:
          repeated ? reflection->AddUInt32(message, field, static_cast<uint32_t>(v))
                   : reflection->SetUInt32(message, field, static_cast<uint32_t>(v));
          break;
        case FieldDescriptor::CPPTYPE_UINT64:
          repeated ? reflection->AddUInt64(message, field, static_cast<uint64_t>(v))
                   : reflection->SetUInt64(message, field, static_cast<uint64_t>(v));
          break;
        case FieldDescriptor::CPPTYPE_BOOL:
          repeated ? reflection->AddBool(message, field, true) : reflection->SetBool(message, field, true);
          break;
        case FieldDescriptor::CPPTYPE_STRING: {
          const std::string s = field->name() + "-" + std::to_string(v);
          repeated ? reflection->AddString(message, field, s) : reflection->SetString(message, field, s);
          break;
        }
        case FieldDescriptor::CPPTYPE_ENUM: {
          // The last value, not the default (0).
          const auto* e = field->enum_type()->value(field->enum_type()->value_count() - 1);
          repeated ? reflection->AddEnum(message, field, e) : reflection->SetEnum(message, field, e);
          break;
        }
        case FieldDescriptor::CPPTYPE_MESSAGE:
          fillEveryField(repeated ? reflection->AddMessage(message, field) : reflection->MutableMessage(message, field),
                         skip, counter);
          break;
      }
    }
  }
}

inline void fillEveryField(google::protobuf::Message* message, const std::set<std::string>& skip = {}) {
  int counter = 0;
  fillEveryField(message, skip, counter);
}

}  // namespace momentum::test
