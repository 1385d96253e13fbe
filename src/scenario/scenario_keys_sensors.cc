// The `sensors` section of the schema: SensorsParams (src/sensors/sensors_params.h), with
// its fault lists (Dropout, DelayChange) that the sensor channels apply to every channel
// alike.
#include <functional>
#include <optional>

#include "scenario/scenario_keys_sections.h"

namespace heavesim::scenario_detail {
namespace {

/// A list of maps with the keys `item_keys` (for messages). Null clears an inherited list
/// (the caller's `clear`); each map item goes to `read_item(view, index)`.
void ReadListOfMaps(ReadContext& ctx, MapView& section, const char* key,
                    const std::vector<const char*>& item_keys, const std::function<void()>& clear,
                    const std::function<void(MapView&, const YNode&)>& read_item) {
  const std::string path = section.KeyPath(key);
  const YNode* list = section.Find(key);
  std::string shape = "{";
  for (size_t i = 0; i < item_keys.size(); ++i) {
    shape += (i ? ", " : "") + std::string(item_keys[i]);
    ctx.NoteKnown(path + "[]." + item_keys[i]);
  }
  shape += "}";
  if (!list) return;
  clear();
  if (list->IsNull()) return;
  if (list->kind != YNode::Kind::kList) {
    ctx.Error(list->pos, path, "expected a list of " + shape + ", got " + Describe(*list));
    return;
  }
  for (size_t i = 0; i < list->items.size(); ++i) {
    const YNode& item = list->items[i];
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    if (item.kind != YNode::Kind::kMap) {
      ctx.Error(item.pos, item_path, "expected a map " + shape + ", got " + Describe(item));
      continue;
    }
    MapView m(&ctx, &item, item_path);
    read_item(m, item);
  }
}

/// A number every item must give; false when absent or bad (both reported).
bool Required(ReadContext& ctx, MapView& m, const YNode& item, const char* key, Range range,
              double* out, const YNode** node) {
  *node = m.Find(key);
  if (!*node) {
    ctx.Error(item.pos, m.KeyPath(key), "required key is missing");
    return false;
  }
  return ReadNumber(ctx, **node, m.KeyPath(key), range, out);
}

// sensors.dropouts: windows [from_s, to_s) without new samples; the channel holds its last
void ReadDropouts(ReadContext& ctx, MapView& sensors, std::vector<Dropout>* dropouts) {
  ReadListOfMaps(
      ctx, sensors, "dropouts", {"from_s", "to_s"}, [&] { dropouts->clear(); },
      [&](MapView& m, const YNode& item) {
        Dropout d;
        const YNode *from = nullptr, *to = nullptr;
        const bool from_ok = Required(ctx, m, item, "from_s", Range::NonNegative(), &d.from_s, &from);
        const bool to_ok = Required(ctx, m, item, "to_s", Range::NonNegative(), &d.to_s, &to);
        // an empty or reversed window is most likely a typo
        if (from_ok && to_ok && !(d.to_s > d.from_s))
          ctx.Error(to->pos, m.KeyPath("to_s"),
                    "must be > " + m.KeyPath("from_s") + " (" + FormatNumber(d.from_s) +
                        "), got " + to->text);
        dropouts->push_back(d);
      });
}

// sensors.delay_changes: the delay of every channel steps to delay_s at at_s
void ReadDelayChanges(ReadContext& ctx, MapView& sensors, std::vector<DelayChange>* changes) {
  std::optional<double> previous_at_s;
  ReadListOfMaps(
      ctx, sensors, "delay_changes", {"at_s", "delay_s"}, [&] { changes->clear(); },
      [&](MapView& m, const YNode& item) {
        DelayChange c;
        const YNode *at = nullptr, *delay = nullptr;
        if (Required(ctx, m, item, "at_s", Range::NonNegative(), &c.at_s, &at)) {
          // the channel applies the last change whose time has come: keep them in order
          if (previous_at_s && !(c.at_s > *previous_at_s))
            ctx.Error(at->pos, m.KeyPath("at_s"),
                      "must be > " + FormatNumber(*previous_at_s) +
                          " (delay changes are in time order), got " + at->text);
          previous_at_s = c.at_s;
        }
        Required(ctx, m, item, "delay_s", Range::NonNegative(), &c.delay_s, &delay);
        changes->push_back(c);
      });
}

}  // namespace

void ReadSensors(ReadContext& ctx, MapView& sensors, SensorsParams* p) {
  sensors.Number("noise_sigma_m", &p->noise_sigma_m, Range::NonNegative());
  // a fraction: 5 % is 0.05, and 5 is most likely that mistake
  sensors.Number("noise_fraction", &p->noise_fraction, Range::Closed(0.0, 1.0));
  sensors.Number("angle_noise_sigma_deg", &p->angle_noise_sigma_deg, Range::NonNegative());
  sensors.Number("delay_s", &p->delay_s, Range::NonNegative());
  sensors.Number("rate_Hz", &p->rate_hz, Range::Positive());
  ReadDropouts(ctx, sensors, &p->dropouts);
  ReadDelayChanges(ctx, sensors, &p->delay_changes);

  // sensors.heave: the boom tip's heave, ideal or from a motion reference unit
  MapView heave = sensors.Section("heave");
  heave.Enum("model", &p->heave_model, {{"ideal", HeaveModel::kIdeal}, {"mru", HeaveModel::kMru}});
  MapView mru = heave.Section("mru");
  MruParams& m = p->mru;
  mru.Number("rate_Hz", &m.rate_hz, Range::Positive());
  mru.Number("latency_s", &m.latency_s, Range::Closed(0.0, 1.0));
  // order 1 would leave one integrator of the accelerometer's bias (sensors/mru.h)
  mru.Integer("filter_order", &m.filter_order, 2, 8);
  mru.Number("filter_corner_period_s", &m.filter_corner_period_s, Range::Positive());
  mru.Number("accelerometer_noise_sigma_mps2", &m.accelerometer_noise_sigma_mps2, Range::NonNegative());
  mru.Number("accelerometer_bias_mps2", &m.accelerometer_bias_mps2, Range{});
  mru.Number("gyro_noise_sigma_rad_s", &m.gyro_noise_sigma_rad_s, Range::NonNegative());
  mru.Number("gyro_bias_rad_s", &m.gyro_bias_rad_s, Range{});
  mru.Enum("heave_output", &m.heave_output,
           {{"high_pass", MruHeaveOutput::kHighPass}, {"gnss_aided", MruHeaveOutput::kGnssAided}});
  mru.Number("gnss_rate_Hz", &m.gnss_rate_hz, Range::Positive());
  mru.Number("gnss_noise_sigma_m", &m.gnss_noise_sigma_m, Range::NonNegative());

  // sensors.swing: the swing-angle sensor's own noise (SI) and delay
  MapView swing = sensors.Section("swing");
  const YNode* swing_sigma = swing.Number("noise_sigma_rad", &p->swing_noise_sigma_rad, Range::NonNegative());
  swing.Number("delay_s", &p->swing_delay_s, Range::NonNegative());
  if (swing_sigma && p->swing_noise_sigma_rad && ctx.Given("sensors.angle_noise_sigma_deg"))
    ctx.Error(swing_sigma->pos, "sensors.swing.noise_sigma_rad",
              "give the swing angles' noise once: sensors.angle_noise_sigma_deg is given too");
}

}  // namespace heavesim::scenario_detail
