// mien's CPU warp against the two ways OpenCV code usually does a triangle-mesh warp,
// on identical inputs in one run (the same fixture as mien_bench_core):
//  - remap: cv::remap (INTER_LINEAR, BORDER_REPLICATE) over a map scan-converted once
//    beforehand (untimed), both with float maps and with the fixed-point maps
//    cv::convertMaps makes (OpenCV's fastest remap path);
//  - warpAffine + mask: the classic face-morph loop (per triangle: bounding rect,
//    getAffineTransform, warpAffine of the rect, fillConvexPoly mask, masked copy),
//    here on 8-bit images (cheaper than the float version most tutorials use).
// Cases: moving=0 is the face smile (most triangles outside the ring do not move, and
// mien copies those); moving=1 moves every vertex, anchors too, so nothing is copied;
// moving=2 is the face smile on the smooth warp's dense mesh (WarpMode::smooth: a few
// pixels between vertices over the face, nothing outside its support), against a
// remap over the whole image's map, as a remap-based smooth warp would do it.
// Everything single-threaded (cv::setNumThreads(0)) unless the name says threads.
// OpenCV puts pixel centres at integers: coordinates are shifted by 0.5 here, once.

#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "mien/warp.h"
#include "warp_fixture.h"

namespace {

using mien::bench::WarpInput;

cv::Mat as_mat(mien::Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, image.pixels.data(), image.stride());
}

/// The scan-converted inverse map in OpenCV's convention (source pixel centres at
/// integers), covering exactly the pixels mien's warper writes.
void scan_converted_map(const WarpInput& in, cv::Mat& map_x, cv::Mat& map_y) {
  const int w = in.source.width, h = in.source.height;
  map_x.create(h, w, CV_32FC1);
  map_y.create(h, w, CV_32FC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      map_x.at<float>(y, x) = static_cast<float>(x);  // uncovered pixels copy themselves
      map_y.at<float>(y, x) = static_cast<float>(y);
    }
  for (const mien::Triangle& t : in.mesh.triangles) {
    const mien::Vec2 a = in.to[t[0]], b = in.to[t[1]], c = in.to[t[2]];
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (det == 0) continue;
    mien::rasterize_triangle(a, b, c, w, h, [&](int x, int y) {
      const double px = x + 0.5, py = y + 0.5;
      const double l1 = ((px - a.x) * (c.y - a.y) - (c.x - a.x) * (py - a.y)) / det;
      const double l2 = ((b.x - a.x) * (py - a.y) - (px - a.x) * (b.y - a.y)) / det;
      const mien::Vec2 s = in.from[t[0]] + l1 * (in.from[t[1]] - in.from[t[0]]) + l2 * (in.from[t[2]] - in.from[t[0]]);
      map_x.at<float>(y, x) = static_cast<float>(s.x - 0.5);
      map_y.at<float>(y, x) = static_cast<float>(s.y - 0.5);
    });
  }
}

/// range(0) = image side; range(1) = 0 for the face smile, 1 for every vertex moving,
/// 2 for the face smile on the smooth warp's dense mesh.
WarpInput input_for(const benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  switch (state.range(1)) {
    case 0: return mien::bench::face_warp_input(size);
    case 1: return mien::bench::moving_warp_input(size);
    default: return mien::bench::smooth_warp_input(size);
  }
}

void finish(benchmark::State& state, const WarpInput& in) {
  state.counters["triangles"] = static_cast<double>(in.mesh.triangles.size());
  state.SetItemsProcessed(state.iterations() * in.source.width * in.source.height);
}

void BM_mien_warp(benchmark::State& state) {
  const WarpInput in = input_for(state);
  mien::Image dst = in.source;
  for (auto _ : state) {
    mien::warp_triangles(in.source, in.from, in.to, in.mesh.triangles, dst, {1});
    benchmark::DoNotOptimize(dst.pixels.data());
    benchmark::ClobberMemory();
  }
  finish(state, in);
}

void BM_opencv_remap_float_map(benchmark::State& state) {
  cv::setNumThreads(0);
  WarpInput in = input_for(state);
  cv::Mat map_x, map_y;
  scan_converted_map(in, map_x, map_y);
  const cv::Mat src = as_mat(in.source);
  cv::Mat dst(src.size(), src.type());
  for (auto _ : state) {
    cv::remap(src, dst, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
  }
  finish(state, in);
}

void BM_opencv_remap_fixed_map(benchmark::State& state) {
  cv::setNumThreads(0);
  WarpInput in = input_for(state);
  cv::Mat map_x, map_y, map_xy, map_frac;
  scan_converted_map(in, map_x, map_y);
  cv::convertMaps(map_x, map_y, map_xy, map_frac, CV_16SC2);
  const cv::Mat src = as_mat(in.source);
  cv::Mat dst(src.size(), src.type());
  for (auto _ : state) {
    cv::remap(src, dst, map_xy, map_frac, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
  }
  finish(state, in);
}

/// The classic per-triangle loop (as in most face-morphing tutorials), 8-bit.
void warp_affine_with_masks(const cv::Mat& src, cv::Mat& dst, const WarpInput& in) {
  for (const mien::Triangle& t : in.mesh.triangles) {
    std::vector<cv::Point2f> s(3), d(3);
    for (int k = 0; k < 3; ++k) {
      s[k] = {static_cast<float>(in.from[t[k]].x - 0.5), static_cast<float>(in.from[t[k]].y - 0.5)};
      d[k] = {static_cast<float>(in.to[t[k]].x - 0.5), static_cast<float>(in.to[t[k]].y - 0.5)};
    }
    const cv::Rect src_rect = cv::boundingRect(s) & cv::Rect(0, 0, src.cols, src.rows);
    const cv::Rect dst_rect = cv::boundingRect(d) & cv::Rect(0, 0, dst.cols, dst.rows);
    if (src_rect.empty() || dst_rect.empty()) continue;
    std::vector<cv::Point2f> s_local(3), d_local(3);
    std::vector<cv::Point> d_int(3);
    for (int k = 0; k < 3; ++k) {
      s_local[k] = s[k] - cv::Point2f(static_cast<float>(src_rect.x), static_cast<float>(src_rect.y));
      d_local[k] = d[k] - cv::Point2f(static_cast<float>(dst_rect.x), static_cast<float>(dst_rect.y));
      d_int[k] = {static_cast<int>(std::lround(d_local[k].x)), static_cast<int>(std::lround(d_local[k].y))};
    }
    const cv::Mat affine = cv::getAffineTransform(s_local, d_local);
    cv::Mat patch;
    cv::warpAffine(src(src_rect), patch, affine, dst_rect.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
    cv::Mat mask = cv::Mat::zeros(dst_rect.size(), CV_8UC1);
    cv::fillConvexPoly(mask, d_int, cv::Scalar(255), cv::LINE_8, 0);
    cv::Mat target = dst(dst_rect);
    patch.copyTo(target, mask);
  }
}

void BM_opencv_warp_affine_masks(benchmark::State& state) {
  cv::setNumThreads(0);
  WarpInput in = input_for(state);
  const cv::Mat src = as_mat(in.source);
  cv::Mat dst = src.clone();
  for (auto _ : state) {
    warp_affine_with_masks(src, dst, in);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
  }
  finish(state, in);
}

}  // namespace

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"size", "moving"});
  for (int moving : {0, 1, 2})
    for (int size : {512, 1024, 2048}) b->Args({size, moving});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_mien_warp)->Apply(sizes);
BENCHMARK(BM_opencv_remap_float_map)->Apply(sizes);
BENCHMARK(BM_opencv_remap_fixed_map)->Apply(sizes);
// Not on the dense mesh: ten thousand warpAffine calls per frame say nothing new.
void paper_mesh_sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"size", "moving"});
  for (int moving : {0, 1})
    for (int size : {512, 1024, 2048}) b->Args({size, moving});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_opencv_warp_affine_masks)->Apply(paper_mesh_sizes);
