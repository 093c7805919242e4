// A component Footfall knows nothing about: republishes each plan with its request_seq
// multiplied by `factor`, logs each plan it passed on, and says once a second how many.
// Built outside the tree against the installed package (docs/writing_components.md shows
// this file); the container loads it by library name.
//
// component_registry.hpp brings in everything a component needs: Component, the topic and
// timer types, logger(), and every message type of idl/ (footfall::msg::FootstepPlan, ...).
#include <footfall/runtime/component_registry.hpp>

#include <cstdint>
#include <memory>

namespace my_pkg {

class PlanDoubler : public footfall::runtime::Component {
 public:
  explicit PlanDoubler(const footfall::runtime::ComponentOptions& options) : Component(options) {
    using footfall::msg::FootstepPlan;
    using footfall::runtime::QosProfile;
    factor_ = declare_parameter<int>("factor", 2, {"request_seq multiplier", 1, 1000});
    pub_ = create_publisher<FootstepPlan>("/test/doubled", QosProfile::Reliable(100));
    sub_ = create_subscription<FootstepPlan>(
        "/test/plans", QosProfile::Reliable(100), [this](const std::shared_ptr<const FootstepPlan>& plan) { OnPlan(*plan); });
    report_ = create_wall_timer(1.0, [this] { logger()->info("{} plans passed on", passed_); });
  }

 private:
  void OnPlan(const footfall::msg::FootstepPlan& plan) {
    // Messages are fastddsgen classes: a field is read with field() and set with field(value).
    auto out = std::make_shared<footfall::msg::FootstepPlan>(plan);
    out->request_seq(plan.request_seq() * static_cast<std::uint32_t>(factor_));
    logger()->info("plan {} ({} steps) -> request_seq {}", plan.request_seq(), plan.steps().size(), out->request_seq());
    pub_->Publish(std::shared_ptr<const footfall::msg::FootstepPlan>(std::move(out)));
    ++passed_;
  }

  int factor_ = 2;
  int passed_ = 0;  // on this component's strand only (the subscription's and the timer's callbacks)
  std::shared_ptr<footfall::runtime::Publisher<footfall::msg::FootstepPlan>> pub_;
  std::shared_ptr<footfall::runtime::Subscription<footfall::msg::FootstepPlan>> sub_;
  std::unique_ptr<footfall::runtime::Timer> report_;
};

}  // namespace my_pkg

FOOTFALL_REGISTER_COMPONENT(my_pkg::PlanDoubler)
