"""Calibration's tool side, by job: data files (:mod:`.data`), simulated data sets from the
virtual robot (:mod:`.simulate`), the fit on a RobotSpec (:mod:`.fit`, calling
:mod:`sensing.calibration`, which holds the algorithm), reports and the files it writes
(:mod:`.report`), and the end-disk error of a calibrated estimator (:mod:`.evaluate`).  The
command is :mod:`tools.cli.calibrate`, the benchmark :mod:`tools.bench.calibration`."""
