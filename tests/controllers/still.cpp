// The skeleton's behaviour: every robot stands still.
#include <automode/controller.h>

class Still : public automode::sdk::Controller {
 public:
  automode::sdk::Wheels step(const automode::sdk::Inputs&, automode::sdk::Random&) override { return {}; }
};
AUTOMODE_CONTROLLER(Still)
