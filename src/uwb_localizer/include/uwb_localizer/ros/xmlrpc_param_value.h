// The ROS parameter server's XmlRpc tree as the core's ParamValue (node_parameters.h), so
// that the node reads its parameters with the same code as the replay tool reads a file.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>

#include "uwb_localizer/node_parameters.h"

namespace uwb_localizer {

ParamValue toParamValue(XmlRpc::XmlRpcValue& value);

}  // namespace uwb_localizer
