"""The hardware path (issue 18): a real robot's recorded or streamed encoder readings in,
shapes out.

- :mod:`.packet`: the UDP datagram a microcontroller sends (header, then float64 channels);
- :mod:`.sources`: recordings from CSV, ROS 1 / ROS 2 bags and MCAP files (``rosbags``), the
  tracker matched to the encoder samples; :mod:`.udp`: the live UDP receiver;
- :mod:`.live`: the live loop;
- :mod:`.pipeline`: batched estimation over samples (status, residual, chi-square, modal
  coefficients, disk poses and their standard deviations);
- :mod:`.output`: the per-sample table (Parquet or CSV, whole or not at all), the summary
  and the error table against ground truth;
- :mod:`.rerun_log`: the recording (offline, or served live);
- :mod:`.bag`: the virtual robot's run written as a ROS 2 bag, and a bag read as a
  calibration data set;
- :mod:`.simulate`: the virtual robot playing the hardware (configurations held for a time,
  sampled at the encoder and tracker rates);
- :mod:`.sender`: the UDP stream sender (real time, with drops, duplicates and reordering);
- :mod:`.cli_estimate`, :mod:`.cli_stream`: the ``estimate`` and ``stream`` commands;
  :mod:`.scenario_bag`: ``scenario --bag``; :mod:`.acceptance`: the issue's measurements.
"""
