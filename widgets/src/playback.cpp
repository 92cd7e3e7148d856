#include "rotavg/widgets/playback.hpp"

#include <QTimer>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace rotavg::widgets {
namespace {

// NaN last, so the finite times form the sorted front.
bool earlier(double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; }

}  // namespace

Playback::Playback(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  timer_->setInterval(kFrameMs);
  connect(timer_, &QTimer::timeout, this, &Playback::tick);
}

void Playback::set_samples(std::vector<double> x, bool times) {
  pause();
  x_ = std::move(x);
  order_.clear();
  ranks_.clear();
  if (!std::is_sorted(x_.begin(), x_.end(), earlier)) {
    order_.resize(x_.size());
    std::iota(order_.begin(), order_.end(), std::size_t(0));
    std::stable_sort(order_.begin(), order_.end(),
                     [&](std::size_t a, std::size_t b) { return earlier(x_[a], x_[b]); });
    ranks_.resize(x_.size());
    for (std::size_t r = 0; r < order_.size(); ++r) ranks_[order_[r]] = r;
  }
  units_per_second_ = times ? 1.0 : std::max(1.0, double(x_.size()) / kIndexSeconds);
  rank_ = 0;
}

void Playback::set_rank(std::size_t rank) {
  if (x_.empty()) return;
  rank_ = std::min(rank, x_.size() - 1);
  if (playing()) restart_clock();
}

void Playback::set_speed(double factor) {
  speed_ = factor;
  if (playing()) restart_clock();
}

bool Playback::playing() const { return timer_->isActive(); }

void Playback::play() {
  if (x_.size() < 2 || playing()) return;
  if (rank_ + 1 >= x_.size()) {
    rank_ = 0;
    emit rank_changed(rank_);
  }
  restart_clock();
  timer_->start();
  emit playing_changed(true);
}

void Playback::pause() {
  if (!playing()) return;
  timer_->stop();
  emit playing_changed(false);
}

void Playback::restart_clock() {
  start_x_ = x_at(rank_);
  clock_.start();
}

void Playback::tick() {
  const double target = start_x_ + clock_.elapsed() * 1e-3 * speed_ * units_per_second_;
  // The last rank at or before the target (times of equal value: the last).
  std::size_t lo = rank_, hi = x_.size();  // x_at(lo) <= target (or lo is where it started)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (earlier(target, x_at(mid)))
      hi = mid;
    else
      lo = mid;
  }
  const bool end = lo + 1 >= x_.size() || std::isnan(x_at(lo + 1));
  if (lo != rank_) {
    rank_ = lo;
    emit rank_changed(rank_);
  }
  if (end) pause();
}

}  // namespace rotavg::widgets
