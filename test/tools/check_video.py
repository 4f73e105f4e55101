#!/usr/bin/env python3
"""check_video.py RECORDING VIDEO SPEED CODEC: ffprobe (Debian's ffmpeg) reads VIDEO as CODEC,
and its duration is within 5% of the recording's simulated time / SPEED."""
import gzip
import json
import subprocess
import sys


def main(recording, video, speed, codec):
    end = [j for j in map(json.loads, gzip.open(recording, 'rt')) if j.get("end")][0]
    probe = json.loads(subprocess.run(
        ["/usr/bin/ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
         "-show_entries", "stream=codec_name,width,height,nb_read_frames:format=duration", "-of", "json", video],
        check=True, capture_output=True, text=True).stdout)
    stream, duration = probe["streams"][0], float(probe["format"]["duration"])
    expected = end["sim_time"] / float(speed)
    assert stream["codec_name"] == codec, f"{video}: {stream['codec_name']}, not {codec}"
    assert abs(duration - expected) <= 0.05 * expected, f"{video}: {duration} s, expected {expected} s within 5%"
    print(f"ok: {video}: {codec} {stream['width']}x{stream['height']}, {stream['nb_read_frames']} frames, "
          f"{duration:.2f} s for {end['sim_time']} s simulated at {speed}x (expected {expected:.2f} s)")


if __name__ == "__main__":
    main(*sys.argv[1:5])
