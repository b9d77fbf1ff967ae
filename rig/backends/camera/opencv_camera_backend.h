// The "opencv" backend: a stereo camera read through OpenCV's VideoCapture (V4L2 devices,
// video files, image sequences, GStreamer pipelines). Rig file:
//
//   components:
//     stereo:
//       backend: opencv
//       source: /dev/video0        # one stream, both eyes side by side (ZED / ELP style)
//       # or two streams grabbed together (grab both, then retrieve both):
//       # left: /dev/video0
//       # right: /dev/video2
//       api: any                   # any | v4l2 | ffmpeg | gstreamer | images
//       width: 640                 # per eye (a side-by-side stream is 2 x width wide)
//       height: 480
//       calibration: stereo.yml    # OpenCV FileStorage (M1 D1 M2 D2 R T R1 R2 P1 P2)
//       # or calibration: {left: left.yaml, right: right.yaml}   (ROS camera_info)
//       # or, for a stream that is already rectified: fx, fy, cx, cy, baseline
//       ffmpeg_options: "input_format;mjpeg|probesize;32"   # api ffmpeg: FFmpeg's open options
//       stamps: frames.stamps      # one stream: "<index> <ns>" per frame, written before the
//                                  # frame (rig/backends/camera/frame_stamps.h): its own stamp
//       open_timeout: 5            # s
//       read_timeout: 1            # s (FFmpeg and GStreamer honour both)
//
// A source is a device index ("0"), a path (relative to the rig file; image sequences
// as printf patterns, frames/left_%06d.png), a URL FFmpeg opens (rtsp://, http://,
// unix:/path/to/socket), or a GStreamer pipeline. With a
// calibration the images are rectified (maps built once, cv::remap per frame) and
// the camera's spec is the rectified pinhole; without one the spec is as given.
//
// The backend's step() grabs the next frame, stamped on the host's steady clock when
// it was grabbed (or, with stamps:, when the producer says it was exposed); read()
// hands it over. A read with no frame since the last one is
// kStale (same sequence number); the end of a file or a device that delivers nothing
// is kNoData naming the source.
#pragma once

#include "rig/backend.h"

#include <memory>

namespace eyehand::rig {

std::unique_ptr<Backend> make_opencv_camera_backend(const BackendContext& context);

}  // namespace eyehand::rig
