"""Calibration's tool side, by job: data files (:mod:`.data`), simulated data sets from the
virtual robot (:mod:`.simulate`), the fit on a RobotSpec (:mod:`.fit`, calling
:mod:`sensing.calibration`), reports and the files it writes (:mod:`.report`).  The command is
:mod:`tools.cli.calibrate`."""
