// The "opencv" backend: cameras read through OpenCV's VideoCapture (V4L2 devices, video
// files, image sequences, FFmpeg URLs, GStreamer pipelines). A stereo camera and any
// number of mono cameras (kind camera). Rig file:
//
//   components:
//     stereo:
//       backend: opencv
//       source: /dev/video0        # one stream, both eyes side by side (ZED / ELP style)
//       # or two streams grabbed together (both grabs at once, on a thread each):
//       # left: /dev/video0
//       # right: /dev/video2
//       # max_pair_gap: 0.02       # s: a pair whose two frames' stamps are further apart is
//       #                          # no pair (kNoData); half the rig's tick by default for two
//       #                          # devices, no limit for files and URLs (stamped when read)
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
//       read_timeout: 1            # s: a frame not grabbed by then is no frame this tick (every API)
//       # device controls, set at open and read back (V4L2; refused or not kept: an error):
//       # fourcc: MJPG, fps: 30, buffer_size: 2, exposure: 0.008 (s, or auto), gain: 40
//     wrist:
//       backend: opencv
//       kind: camera
//       source: /dev/video4        # the same keys as one stream above (no max_pair_gap)
//       calibration: wrist.yaml    # ROS camera_info, or OpenCV camera_matrix +
//                                  # distortion_coefficients; or fx, fy, cx, cy
//
// A source is a device index ("0"), a path (relative to the rig file; an image sequence
// as a printf pattern, frames/left_%06d.png, read with api: images), a URL FFmpeg opens
// (rtsp://, http://, unix:/path/to/socket), or a GStreamer pipeline. With a calibration
// the images are rectified (maps built once, cv::remap per frame) and the camera's spec
// is the rectified pinhole; without one the spec is as given.
//
// The backend's step() grabs the next frame of every active camera, each stream on its
// own thread, and waits for them up to read_timeout (capture_stream.h). A frame is
// stamped with, in order: the stamps file's time, the V4L2 driver's buffer time, the
// time its grab returned (frame_timing.h); how each camera's frames were stamped and its
// pairs' gaps are in the backend's info_json() and said on stderr at cleanup. A read with
// no frame since the last one is kStale (same sequence number); the end of a file, a
// device that delivers nothing by the deadline or a pair too far apart is kNoData naming
// the source.
#pragma once

#include "rig/backend.h"

#include <memory>

namespace eyehand::rig {

std::unique_ptr<Backend> make_opencv_camera_backend(const BackendContext& context);

}  // namespace eyehand::rig
