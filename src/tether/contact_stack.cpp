#include "tava/tether/contact_stack.hpp"

#include <stdexcept>

namespace tava {

ContactStack::ContactStack(const Vec3& reel) { entries_.push_back(ContactPoint{reel}); }

const ContactPoint* ContactStack::previous() const {
  return entries_.size() > 1 ? &entries_[entries_.size() - 2] : nullptr;
}

void ContactStack::push(const Vec3& point, ObjectId object) {
  const ContactPoint& below = active();
  const double segment = (point - below.point).norm();
  entries_.push_back(ContactPoint{point, object, segment, below.static_length + segment});
}

void ContactStack::pop() {
  if (entries_.size() == 1) {
    throw std::logic_error("ContactStack::pop: only the reel is left");
  }
  entries_.pop_back();
}

TetherSplit split_tether(const ContactStack& stack, const Vec3& uav_position) {
  TetherSplit split;
  split.static_length = stack.static_length();
  split.effective = to_tether(uav_position - stack.active().point);
  split.commanded = split.effective;
  split.commanded.length += split.static_length;
  return split;
}

Vec3 position_from_tether(const ContactStack& stack, const TetherCoordinates& total) {
  TetherCoordinates effective = total;
  effective.length -= stack.static_length();
  return stack.active().point + to_cartesian(effective);
}

}  // namespace tava
