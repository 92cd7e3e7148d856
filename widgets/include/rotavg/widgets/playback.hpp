// The plot panel's time slider and play button behind the scenes: the
// samples in time order, a current one, and playing: a QTimer moves the
// current sample on at the data's own pace (times in seconds; without times
// the whole set in kIndexSeconds) times the speed, skipping the samples a
// frame has no time for, and stops at the last. Nothing blocks the window,
// and 10^6 samples cost one sort when the times are out of order.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <cstddef>
#include <vector>

class QTimer;

namespace rotavg::widgets {

class Playback : public QObject {
  Q_OBJECT
 public:
  static constexpr double kIndexSeconds = 20;  // a set without times, at x1
  static constexpr int kFrameMs = 30;

  explicit Playback(QObject* parent = nullptr);

  // The samples' x (times when `times`, else indices): pauses, the current
  // sample becomes the first in time.
  void set_samples(std::vector<double> x, bool times);
  std::size_t size() const { return x_.size(); }
  // Rank in time order <-> sample index.
  std::size_t sample_at(std::size_t rank) const { return order_.empty() ? rank : order_[rank]; }
  std::size_t rank_of(std::size_t sample) const { return ranks_.empty() ? sample : ranks_[sample]; }
  double x_at(std::size_t rank) const { return x_[sample_at(rank)]; }

  std::size_t rank() const { return rank_; }
  // Moves the current sample without saying so (it came from elsewhere); a
  // playing clock goes on from there.
  void set_rank(std::size_t rank);
  void set_speed(double factor);
  double speed() const { return speed_; }

  void play();  // from the start when at the last sample
  void pause();
  bool playing() const;

 signals:
  void rank_changed(std::size_t rank);  // by playing
  void playing_changed(bool playing);

 private:
  void tick();
  void restart_clock();

  std::vector<double> x_;
  std::vector<std::size_t> order_, ranks_;  // empty: already in time order
  double units_per_second_ = 1;
  double speed_ = 1;
  std::size_t rank_ = 0;
  double start_x_ = 0;
  QElapsedTimer clock_;
  QTimer* timer_;
};

}  // namespace rotavg::widgets
