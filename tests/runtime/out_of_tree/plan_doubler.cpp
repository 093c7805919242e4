// A component Footfall knows nothing about: republishes each plan with its request_seq
// doubled. Built outside the tree; the container loads it by library name.
#include <footfall/runtime/component_registry.hpp>

namespace my_pkg {

class PlanDoubler : public footfall::runtime::Component {
 public:
  explicit PlanDoubler(const footfall::runtime::ComponentOptions& options) : Component(options) {
    using footfall::msg::FootstepPlan;
    pub_ = create_publisher<FootstepPlan>("/test/doubled", footfall::runtime::QosProfile::Reliable(100));
    sub_ = create_subscription<FootstepPlan>(
        "/test/plans", footfall::runtime::QosProfile::Reliable(100), [this](const std::shared_ptr<const FootstepPlan>& p) {
          auto out = std::make_shared<FootstepPlan>(*p);
          out->request_seq(p->request_seq() * 2);
          pub_->Publish(std::shared_ptr<const FootstepPlan>(std::move(out)));
        });
  }

 private:
  std::shared_ptr<footfall::runtime::Publisher<footfall::msg::FootstepPlan>> pub_;
  std::shared_ptr<footfall::runtime::Subscription<footfall::msg::FootstepPlan>> sub_;
};

}  // namespace my_pkg

FOOTFALL_REGISTER_COMPONENT(my_pkg::PlanDoubler)
