#include "footfall/bag/graph_tap.hpp"

#include "footfall/bag/typed_cdr.hpp"

namespace footfall::bag {

namespace fr = footfall::runtime;

namespace {

fr::ComponentOptions TapOptions(fr::Context* context, const std::string& name) {
  if (context == nullptr) throw std::invalid_argument("graph tap: no context");
  fr::ComponentOptions o;
  o.context = context;
  o.name = name;
  return o;
}

}  // namespace

GraphTap::GraphTap(fr::Context* context, const std::string& name, Sink sink, std::function<bool(const std::string&)> want)
    : Component(TapOptions(context, name)), sink_(std::move(sink)) {
  if (!sink_) throw std::invalid_argument("graph tap: no sink");
  for (const auto& t : context->Topics()) {
    if (want && !want(t.name)) continue;
    // A type Footfall does not ship has no type support here: it cannot be a topic of a
    // graph built from Footfall's components, so nothing is missed.
    if (VisitMessageType(t.dds_type_name, [&](auto* type) {
          using T = std::remove_pointer_t<decltype(type)>;
          Tap<T>(t.name, t.dds_type_name);
        }))
      topics_.push_back(t.name);
  }
  attaching_ = false;
}

GraphTap::~GraphTap() { subscriptions_.clear(); }

template <class T>
void GraphTap::Tap(const std::string& topic, const std::string& dds_type) {
  // Transient-local, so a latched sample published before the tap (CameraInfo, from the
  // camera's constructor) is delivered now; in the process only: the tap makes no DDS
  // reader. Inline: the sample is seen inside Publish(), in publication order.
  fr::QosProfile qos = fr::QosProfile::Latched().IntraProcessOnly();
  auto sub = create_subscription<T>(
      topic, qos,
      [this, topic, dds_type](const std::shared_ptr<const T>& msg) {
        if (!ToCdr(*msg, &scratch_)) {
          ++failures_;
          return;
        }
        const fr::Strand* strand = fr::Strand::Current();
        static const std::string kNone;
        sink_(TappedSample{topic, dds_type, strand ? strand->name() : kNone, now(), attaching_, scratch_});
      },
      fr::SubscriptionOptions{fr::Delivery::kInline});
  subscriptions_.push_back(std::move(sub));
}

}  // namespace footfall::bag
