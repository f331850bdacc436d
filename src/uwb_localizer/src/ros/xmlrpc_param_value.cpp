#include "uwb_localizer/ros/xmlrpc_param_value.h"

namespace uwb_localizer {

ParamValue toParamValue(XmlRpc::XmlRpcValue& value) {
  ParamValue out;
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      out.type = ParamValue::Type::kBool;
      out.boolean = static_cast<bool>(value);
      break;
    case XmlRpc::XmlRpcValue::TypeInt:
      out.type = ParamValue::Type::kInt;
      out.integer = static_cast<int>(value);
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      out.type = ParamValue::Type::kDouble;
      out.real = static_cast<double>(value);
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      out.type = ParamValue::Type::kString;
      out.text = static_cast<std::string>(value);
      break;
    case XmlRpc::XmlRpcValue::TypeArray:
      out.type = ParamValue::Type::kList;
      for (int i = 0; i < value.size(); ++i) out.list.push_back(toParamValue(value[i]));
      break;
    case XmlRpc::XmlRpcValue::TypeStruct:
      out.type = ParamValue::Type::kMap;
      for (auto& entry : value) out.map[entry.first] = toParamValue(entry.second);
      break;
    default:
      break;  // kNone: dates, binary, invalid
  }
  return out;
}

}  // namespace uwb_localizer
