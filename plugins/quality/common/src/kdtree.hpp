// A thin nanoflann adaptor over a vector of fixed-size Eigen points, shared by the quality
// measures (nanoflann needs the dataset to outlive the index: the adaptor holds a reference).
#pragma once
#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rslam::quality {

template <int D>
struct PointVectorAdaptor {
  using Point = Eigen::Matrix<double, D, 1>;
  const std::vector<Point, Eigen::aligned_allocator<Point>>& points;

  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i](static_cast<Eigen::Index>(dim)); }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

template <int D>
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointVectorAdaptor<D>>,
                                                   PointVectorAdaptor<D>, D, std::uint32_t>;

template <int D>
using PointVector = std::vector<Eigen::Matrix<double, D, 1>, Eigen::aligned_allocator<Eigen::Matrix<double, D, 1>>>;

}  // namespace rslam::quality
