#pragma once
/// Table III's row as its message (warehouse_msgs/Metrics): the one conversion warehousim's fleet
/// node and warehouse_status publish with. Not in the ROS-free library: warehouse_model_conversion.
#include <warehouse_msgs/LifelongMetrics.h>
#include <warehouse_msgs/Metrics.h>

#include "warehouse_model/lifelong_metrics.h"
#include "warehouse_model/run_metrics.h"

namespace warehouse_model
{
/// Every figure of the row (order_violations as counted there), the loading sequences as
/// "Truck-2: BA-CCA-A". The caller sets what a row does not know: header, pallets_ordered,
/// pallets_undeliverable, complete.
warehouse_msgs::Metrics toMessage(const RunMetrics& m);

/// A lifelong run's figures (lifelong_metrics.h); the caller sets header and final.
warehouse_msgs::LifelongMetrics toMessage(const LifelongMetrics& m);

}  // namespace warehouse_model
