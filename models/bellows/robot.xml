<mujoco model="bellows">
  <compiler angle="radian"/>

  <option timestep="0.001" integrator="discrete"/>

  <worldbody>
    <body name="mount">
      <joint name="base_tilt" armature="0.01" damping="1" axis="1 0 0"/>
      <geom name="base_plate" size="0.075 0.004" pos="0 0 -0.004" type="cylinder" contype="0" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="0"/>
      <geom name="rod_base" size="0.002 0.00156589" pos="0 0 0.00156589" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
      <site name="s@0" size="0.001"/>
      <site name="tendon5@0" size="0.0015" pos="0.0642095 -0.0113219 0"/>
      <site name="tendon6@0" size="0.0015" pos="0.0642095 0.0113219 0"/>
      <site name="tendon7@0" size="0.0015" pos="0.0113219 0.0642095 0"/>
      <site name="tendon8@0" size="0.0015" pos="-0.0113219 0.0642095 0"/>
      <site name="tendon9@0" size="0.0015" pos="-0.0642095 0.0113219 0"/>
      <site name="tendon10@0" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
      <site name="tendon11@0" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
      <site name="tendon12@0" size="0.0015" pos="0.0113219 -0.0642095 0"/>
      <body name="link0" pos="0 0 0.00313177">
        <joint name="j0x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
        <joint name="j0y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
        <geom name="rod0" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
        <body name="link1" pos="0 0 0.00626354">
          <joint name="j1y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
          <joint name="j1x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
          <geom name="rod1" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
          <body name="link2" pos="0 0 0.00626354">
            <joint name="j2x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
            <joint name="j2y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
            <geom name="rod2" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
            <body name="link3" pos="0 0 0.00626354">
              <joint name="j3y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
              <joint name="j3x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
              <geom name="rod3" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
              <body name="link4" pos="0 0 0.00626354">
                <joint name="j4x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                <joint name="j4y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                <geom name="rod4" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                <body name="link5" pos="0 0 0.00626354">
                  <joint name="j5y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                  <joint name="j5x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                  <geom name="rod5" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                  <body name="link6" pos="0 0 0.00626354">
                    <joint name="j6x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                    <joint name="j6y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                    <geom name="rod6" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                    <body name="link7" pos="0 0 0.00626354">
                      <joint name="j7y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                      <joint name="j7x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                      <geom name="rod7" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                      <body name="link8" pos="0 0 0.00626354">
                        <joint name="j8x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                        <joint name="j8y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                        <geom name="rod8" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                        <body name="link9" pos="0 0 0.00626354">
                          <joint name="j9y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                          <joint name="j9x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                          <geom name="rod9" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                          <body name="link10" pos="0 0 0.00626354">
                            <joint name="j10x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                            <joint name="j10y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                            <geom name="rod10" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                            <body name="link11" pos="0 0 0.00626354">
                              <joint name="j11y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                              <joint name="j11x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                              <geom name="rod11" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                              <body name="link12" pos="0 0 0.00626354">
                                <joint name="j12x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                <joint name="j12y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                <geom name="rod12" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                <body name="link13" pos="0 0 0.00626354">
                                  <joint name="j13y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                  <joint name="j13x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                  <geom name="rod13" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                  <body name="link14" pos="0 0 0.00626354">
                                    <joint name="j14x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                    <joint name="j14y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                    <geom name="rod14" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                    <body name="link15" pos="0 0 0.00626354">
                                      <joint name="j15y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                      <joint name="j15x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                      <geom name="rod15" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                      <body name="link16" pos="0 0 0.00626354">
                                        <joint name="j16x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                        <joint name="j16y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                        <geom name="rod16" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                        <body name="link17" pos="0 0 0.00626354">
                                          <joint name="j17y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                          <joint name="j17x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                          <geom name="rod17" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                          <body name="link18" pos="0 0 0.00626354">
                                            <joint name="j18x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                            <joint name="j18y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                            <geom name="rod18" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                            <body name="link19" pos="0 0 0.00626354">
                                              <joint name="j19y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                              <joint name="j19x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                              <geom name="rod19" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                              <body name="link20" pos="0 0 0.00626354">
                                                <joint name="j20x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                <joint name="j20y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                <geom name="rod20" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                <body name="link21" pos="0 0 0.00626354">
                                                  <joint name="j21y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                  <joint name="j21x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                  <geom name="rod21" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                  <body name="link22" pos="0 0 0.00626354">
                                                    <joint name="j22x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                    <joint name="j22y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                    <geom name="rod22" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                    <body name="link23" pos="0 0 0.00626354">
                                                      <joint name="j23y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                      <joint name="j23x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                      <geom name="rod23" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                      <body name="link24" pos="0 0 0.00626354">
                                                        <joint name="j24x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                        <joint name="j24y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                        <geom name="rod24" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                        <body name="link25" pos="0 0 0.00626354">
                                                          <joint name="j25y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                          <joint name="j25x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                          <geom name="rod25" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                          <body name="link26" pos="0 0 0.00626354">
                                                            <joint name="j26x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                            <joint name="j26y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                            <geom name="rod26" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                            <body name="link27" pos="0 0 0.00626354">
                                                              <joint name="j27y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                              <joint name="j27x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                              <geom name="rod27" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                              <body name="link28" pos="0 0 0.00626354">
                                                                <joint name="j28x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                <joint name="j28y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                <geom name="rod28" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                <body name="link29" pos="0 0 0.00626354">
                                                                  <joint name="j29y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                  <joint name="j29x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                  <geom name="rod29" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                  <body name="link30" pos="0 0 0.00626354">
                                                                    <joint name="j30x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                    <joint name="j30y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                    <geom name="rod30" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                    <body name="link31" pos="0 0 0.00626354">
                                                                      <joint name="j31y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                      <joint name="j31x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                      <geom name="rod31" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                      <body name="link32" pos="0 0 0.00626354">
                                                                        <joint name="j32x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                        <joint name="j32y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                        <geom name="rod32" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                        <body name="link33" pos="0 0 0.00626354">
                                                                          <joint name="j33y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                          <joint name="j33x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                          <geom name="rod33" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                          <body name="link34" pos="0 0 0.00626354">
                                                                            <joint name="j34x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                            <joint name="j34y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                            <geom name="rod34" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                            <body name="link35" pos="0 0 0.00626354">
                                                                              <joint name="j35y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                              <joint name="j35x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                              <geom name="rod35" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                              <body name="link36" pos="0 0 0.00626354">
                                                                                <joint name="j36x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                <joint name="j36y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                <geom name="rod36" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                <body name="link37" pos="0 0 0.00626354">
                                                                                  <joint name="j37y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                  <joint name="j37x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                  <geom name="rod37" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                  <body name="link38" pos="0 0 0.00626354">
                                                                                    <joint name="j38x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                    <joint name="j38y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                    <geom name="rod38" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                    <body name="link39" pos="0 0 0.00626354">
                                                                                      <joint name="j39y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                      <joint name="j39x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                      <geom name="rod39" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                      <body name="link40" pos="0 0 0.00626354">
                                                                                        <joint name="j40x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                        <joint name="j40y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                        <geom name="rod40" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                        <body name="link41" pos="0 0 0.00626354">
                                                                                          <joint name="j41y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                          <joint name="j41x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                          <geom name="rod41" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                          <body name="link42" pos="0 0 0.00626354">
                                                                                            <joint name="j42x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                            <joint name="j42y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                            <geom name="rod42" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                            <body name="link43" pos="0 0 0.00626354">
                                                                                              <joint name="j43y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                              <joint name="j43x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                              <geom name="rod43" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                              <body name="link44" pos="0 0 0.00626354">
                                                                                                <joint name="j44x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                                <joint name="j44y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                                <geom name="rod44" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                <body name="link45" pos="0 0 0.00626354">
                                                                                                  <joint name="j45y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                                  <joint name="j45x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                                  <geom name="rod45" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                  <body name="link46" pos="0 0 0.00626354">
                                                                                                    <joint name="j46x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                                    <joint name="j46y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                                    <geom name="rod46" size="0.002 0.00313177" pos="0 0 0.00313177" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                    <body name="link47" pos="0 0 0.00626354">
                                                                                                      <joint name="j47y" stiffness="165.279" damping="3.30558" axis="0 1 0"/>
                                                                                                      <joint name="j47x" stiffness="165.279" damping="3.30558" axis="1 0 0"/>
                                                                                                      <geom name="rod47" size="0.002 0.00156589" pos="0 0 0.00156589" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                      <body name="disk6" pos="0 0 0.00313177">
                                                                                                        <geom name="disk6_geom" size="0.075 0.004" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1100"/>
                                                                                                        <site name="s@6" size="0.001"/>
                                                                                                        <site name="string1@6" size="0.0015" pos="0.0461034 0.0461034 0"/>
                                                                                                        <site name="string2@6" size="0.0015" pos="-0.0461034 0.0461034 0"/>
                                                                                                        <site name="string3@6" size="0.0015" pos="-0.0461034 -0.0461034 0"/>
                                                                                                        <site name="string4@6" size="0.0015" pos="0.0461034 -0.0461034 0"/>
                                                                                                        <site name="tendon5@6" size="0.0015" pos="0.0642095 -0.0113219 0"/>
                                                                                                        <site name="tendon6@6" size="0.0015" pos="0.0642095 0.0113219 0"/>
                                                                                                        <site name="tendon7@6" size="0.0015" pos="0.0113219 0.0642095 0"/>
                                                                                                        <site name="tendon8@6" size="0.0015" pos="-0.0113219 0.0642095 0"/>
                                                                                                        <site name="tendon9@6" size="0.0015" pos="-0.0642095 0.0113219 0"/>
                                                                                                        <site name="tendon10@6" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
                                                                                                        <site name="tendon11@6" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
                                                                                                        <site name="tendon12@6" size="0.0015" pos="0.0113219 -0.0642095 0"/>
                                                                                                      </body>
                                                                                                    </body>
                                                                                                  </body>
                                                                                                </body>
                                                                                              </body>
                                                                                            </body>
                                                                                          </body>
                                                                                        </body>
                                                                                      </body>
                                                                                      <body name="disk5" pos="0 0 0.00313177">
                                                                                        <geom name="disk5_geom" size="0.075 0.004" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1100"/>
                                                                                        <site name="s@5" size="0.001"/>
                                                                                        <site name="string1@5" size="0.0015" pos="0.0461034 0.0461034 0"/>
                                                                                        <site name="string2@5" size="0.0015" pos="-0.0461034 0.0461034 0"/>
                                                                                        <site name="string3@5" size="0.0015" pos="-0.0461034 -0.0461034 0"/>
                                                                                        <site name="string4@5" size="0.0015" pos="0.0461034 -0.0461034 0"/>
                                                                                        <site name="tendon5@5" size="0.0015" pos="0.0642095 -0.0113219 0"/>
                                                                                        <site name="tendon6@5" size="0.0015" pos="0.0642095 0.0113219 0"/>
                                                                                        <site name="tendon7@5" size="0.0015" pos="0.0113219 0.0642095 0"/>
                                                                                        <site name="tendon8@5" size="0.0015" pos="-0.0113219 0.0642095 0"/>
                                                                                        <site name="tendon9@5" size="0.0015" pos="-0.0642095 0.0113219 0"/>
                                                                                        <site name="tendon10@5" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
                                                                                        <site name="tendon11@5" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
                                                                                        <site name="tendon12@5" size="0.0015" pos="0.0113219 -0.0642095 0"/>
                                                                                      </body>
                                                                                    </body>
                                                                                  </body>
                                                                                </body>
                                                                              </body>
                                                                            </body>
                                                                          </body>
                                                                        </body>
                                                                      </body>
                                                                      <body name="disk4" pos="0 0 0.00313177">
                                                                        <geom name="disk4_geom" size="0.075 0.004" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1100"/>
                                                                        <site name="s@4" size="0.001"/>
                                                                        <site name="string1@4" size="0.0015" pos="0.0461034 0.0461034 0"/>
                                                                        <site name="string2@4" size="0.0015" pos="-0.0461034 0.0461034 0"/>
                                                                        <site name="string3@4" size="0.0015" pos="-0.0461034 -0.0461034 0"/>
                                                                        <site name="string4@4" size="0.0015" pos="0.0461034 -0.0461034 0"/>
                                                                        <site name="tendon5@4" size="0.0015" pos="0.0642095 -0.0113219 0"/>
                                                                        <site name="tendon6@4" size="0.0015" pos="0.0642095 0.0113219 0"/>
                                                                        <site name="tendon7@4" size="0.0015" pos="0.0113219 0.0642095 0"/>
                                                                        <site name="tendon8@4" size="0.0015" pos="-0.0113219 0.0642095 0"/>
                                                                        <site name="tendon9@4" size="0.0015" pos="-0.0642095 0.0113219 0"/>
                                                                        <site name="tendon10@4" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
                                                                        <site name="tendon11@4" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
                                                                        <site name="tendon12@4" size="0.0015" pos="0.0113219 -0.0642095 0"/>
                                                                      </body>
                                                                    </body>
                                                                  </body>
                                                                </body>
                                                              </body>
                                                            </body>
                                                          </body>
                                                        </body>
                                                      </body>
                                                      <body name="disk3" pos="0 0 0.00313177">
                                                        <geom name="disk3_geom" size="0.075 0.004" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1100"/>
                                                        <site name="s@3" size="0.001"/>
                                                        <site name="string3@3" size="0.0015" pos="-0.0461034 -0.0461034 0"/>
                                                        <site name="string4@3" size="0.0015" pos="0.0461034 -0.0461034 0"/>
                                                        <site name="tendon5@3" size="0.0015" pos="0.0642095 -0.0113219 0"/>
                                                        <site name="tendon6@3" size="0.0015" pos="0.0642095 0.0113219 0"/>
                                                        <site name="tendon7@3" size="0.0015" pos="0.0113219 0.0642095 0"/>
                                                        <site name="tendon8@3" size="0.0015" pos="-0.0113219 0.0642095 0"/>
                                                        <site name="tendon9@3" size="0.0015" pos="-0.0642095 0.0113219 0"/>
                                                        <site name="tendon10@3" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
                                                        <site name="tendon11@3" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
                                                        <site name="tendon12@3" size="0.0015" pos="0.0113219 -0.0642095 0"/>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                      <body name="disk2" pos="0 0 0.00313177">
                                        <geom name="disk2_geom" size="0.075 0.004" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1100"/>
                                        <site name="s@2" size="0.001"/>
                                        <site name="string3@2" size="0.0015" pos="-0.0461034 -0.0461034 0"/>
                                        <site name="string4@2" size="0.0015" pos="0.0461034 -0.0461034 0"/>
                                        <site name="tendon5@2" size="0.0015" pos="0.0642095 -0.0113219 0"/>
                                        <site name="tendon6@2" size="0.0015" pos="0.0642095 0.0113219 0"/>
                                        <site name="tendon7@2" size="0.0015" pos="0.0113219 0.0642095 0"/>
                                        <site name="tendon8@2" size="0.0015" pos="-0.0113219 0.0642095 0"/>
                                        <site name="tendon9@2" size="0.0015" pos="-0.0642095 0.0113219 0"/>
                                        <site name="tendon10@2" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
                                        <site name="tendon11@2" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
                                        <site name="tendon12@2" size="0.0015" pos="0.0113219 -0.0642095 0"/>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="disk1" pos="0 0 0.00313177">
                        <geom name="disk1_geom" size="0.075 0.004" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1100"/>
                        <site name="s@1" size="0.001"/>
                        <site name="tendon5@1" size="0.0015" pos="0.0642095 -0.0113219 0"/>
                        <site name="tendon6@1" size="0.0015" pos="0.0642095 0.0113219 0"/>
                        <site name="tendon7@1" size="0.0015" pos="0.0113219 0.0642095 0"/>
                        <site name="tendon8@1" size="0.0015" pos="-0.0113219 0.0642095 0"/>
                        <site name="tendon9@1" size="0.0015" pos="-0.0642095 0.0113219 0"/>
                        <site name="tendon10@1" size="0.0015" pos="-0.0642095 -0.0113219 0"/>
                        <site name="tendon11@1" size="0.0015" pos="-0.0113219 -0.0642095 0"/>
                        <site name="tendon12@1" size="0.0015" pos="0.0113219 -0.0642095 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="string1" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.100217">
      <site site="string1@4"/>
      <site site="string1@5"/>
      <site site="string1@6"/>
    </spatial>
    <spatial name="string2" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.100217">
      <site site="string2@4"/>
      <site site="string2@5"/>
      <site site="string2@6"/>
    </spatial>
    <spatial name="string3" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.200433">
      <site site="string3@2"/>
      <site site="string3@3"/>
      <site site="string3@4"/>
      <site site="string3@5"/>
      <site site="string3@6"/>
    </spatial>
    <spatial name="string4" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.200433">
      <site site="string4@2"/>
      <site site="string4@3"/>
      <site site="string4@4"/>
      <site site="string4@5"/>
      <site site="string4@6"/>
    </spatial>
    <spatial name="tendon5" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon5@0"/>
      <site site="tendon5@1"/>
      <site site="tendon5@2"/>
      <site site="tendon5@3"/>
      <site site="tendon5@4"/>
      <site site="tendon5@5"/>
      <site site="tendon5@6"/>
    </spatial>
    <spatial name="tendon6" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon6@0"/>
      <site site="tendon6@1"/>
      <site site="tendon6@2"/>
      <site site="tendon6@3"/>
      <site site="tendon6@4"/>
      <site site="tendon6@5"/>
      <site site="tendon6@6"/>
    </spatial>
    <spatial name="tendon7" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon7@0"/>
      <site site="tendon7@1"/>
      <site site="tendon7@2"/>
      <site site="tendon7@3"/>
      <site site="tendon7@4"/>
      <site site="tendon7@5"/>
      <site site="tendon7@6"/>
    </spatial>
    <spatial name="tendon8" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon8@0"/>
      <site site="tendon8@1"/>
      <site site="tendon8@2"/>
      <site site="tendon8@3"/>
      <site site="tendon8@4"/>
      <site site="tendon8@5"/>
      <site site="tendon8@6"/>
    </spatial>
    <spatial name="tendon9" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon9@0"/>
      <site site="tendon9@1"/>
      <site site="tendon9@2"/>
      <site site="tendon9@3"/>
      <site site="tendon9@4"/>
      <site site="tendon9@5"/>
      <site site="tendon9@6"/>
    </spatial>
    <spatial name="tendon10" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon10@0"/>
      <site site="tendon10@1"/>
      <site site="tendon10@2"/>
      <site site="tendon10@3"/>
      <site site="tendon10@4"/>
      <site site="tendon10@5"/>
      <site site="tendon10@6"/>
    </spatial>
    <spatial name="tendon11" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon11@0"/>
      <site site="tendon11@1"/>
      <site site="tendon11@2"/>
      <site site="tendon11@3"/>
      <site site="tendon11@4"/>
      <site site="tendon11@5"/>
      <site site="tendon11@6"/>
    </spatial>
    <spatial name="tendon12" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.30065">
      <site site="tendon12@0"/>
      <site site="tendon12@1"/>
      <site site="tendon12@2"/>
      <site site="tendon12@3"/>
      <site site="tendon12@4"/>
      <site site="tendon12@5"/>
      <site site="tendon12@6"/>
    </spatial>
    <spatial name="loop:loop5_6" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.623944">
      <site site="tendon5@0"/>
      <site site="tendon5@1"/>
      <site site="tendon5@2"/>
      <site site="tendon5@3"/>
      <site site="tendon5@4"/>
      <site site="tendon5@5"/>
      <site site="tendon5@6"/>
      <site site="tendon6@6"/>
      <site site="tendon6@5"/>
      <site site="tendon6@4"/>
      <site site="tendon6@3"/>
      <site site="tendon6@2"/>
      <site site="tendon6@1"/>
      <site site="tendon6@0"/>
    </spatial>
    <spatial name="loop:loop9_10" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.623944">
      <site site="tendon9@0"/>
      <site site="tendon9@1"/>
      <site site="tendon9@2"/>
      <site site="tendon9@3"/>
      <site site="tendon9@4"/>
      <site site="tendon9@5"/>
      <site site="tendon9@6"/>
      <site site="tendon10@6"/>
      <site site="tendon10@5"/>
      <site site="tendon10@4"/>
      <site site="tendon10@3"/>
      <site site="tendon10@2"/>
      <site site="tendon10@1"/>
      <site site="tendon10@0"/>
    </spatial>
    <spatial name="loop:loop7_8" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.623944">
      <site site="tendon7@0"/>
      <site site="tendon7@1"/>
      <site site="tendon7@2"/>
      <site site="tendon7@3"/>
      <site site="tendon7@4"/>
      <site site="tendon7@5"/>
      <site site="tendon7@6"/>
      <site site="tendon8@6"/>
      <site site="tendon8@5"/>
      <site site="tendon8@4"/>
      <site site="tendon8@3"/>
      <site site="tendon8@2"/>
      <site site="tendon8@1"/>
      <site site="tendon8@0"/>
    </spatial>
    <spatial name="loop:loop11_12" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.623944">
      <site site="tendon11@0"/>
      <site site="tendon11@1"/>
      <site site="tendon11@2"/>
      <site site="tendon11@3"/>
      <site site="tendon11@4"/>
      <site site="tendon11@5"/>
      <site site="tendon11@6"/>
      <site site="tendon12@6"/>
      <site site="tendon12@5"/>
      <site site="tendon12@4"/>
      <site site="tendon12@3"/>
      <site site="tendon12@2"/>
      <site site="tendon12@1"/>
      <site site="tendon12@0"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="spring:string1" tendon="string1" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string2" tendon="string2" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string3" tendon="string3" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string4" tendon="string4" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="servo:loop5_6" tendon="loop:loop5_6" ctrlrange="0 100" ctrllimited="true" forcelimited="true" forcerange="-3000 0" input="pos" biastype="affine" gainprm="500000" biasprm="0 -500000"/>
    <general name="servo:loop9_10" tendon="loop:loop9_10" ctrlrange="0 100" ctrllimited="true" forcelimited="true" forcerange="-3000 0" input="pos" biastype="affine" gainprm="500000" biasprm="0 -500000"/>
    <general name="servo:loop7_8" tendon="loop:loop7_8" ctrlrange="0 100" ctrllimited="true" forcelimited="true" forcerange="-3000 0" input="pos" biastype="affine" gainprm="500000" biasprm="0 -500000"/>
    <general name="servo:loop11_12" tendon="loop:loop11_12" ctrlrange="0 100" ctrllimited="true" forcelimited="true" forcerange="-3000 0" input="pos" biastype="affine" gainprm="500000" biasprm="0 -500000"/>
    <general name="servo:base_tilt" joint="base_tilt" ctrlrange="-3.14159 3.14159" ctrllimited="true" input="pos" biastype="affine" gainprm="10000" biasprm="0 -10000 -50"/>
  </actuator>

  <sensor>

    <tendonpos tendon="string1" name="len:string1"/>

    <tendonpos tendon="string2" name="len:string2"/>

    <tendonpos tendon="string3" name="len:string3"/>

    <tendonpos tendon="string4" name="len:string4"/>

    <tendonpos tendon="tendon5" name="len:tendon5"/>

    <tendonpos tendon="tendon6" name="len:tendon6"/>

    <tendonpos tendon="tendon7" name="len:tendon7"/>

    <tendonpos tendon="tendon8" name="len:tendon8"/>

    <tendonpos tendon="tendon9" name="len:tendon9"/>

    <tendonpos tendon="tendon10" name="len:tendon10"/>

    <tendonpos tendon="tendon11" name="len:tendon11"/>

    <tendonpos tendon="tendon12" name="len:tendon12"/>

    <tendonpos tendon="loop:loop5_6" name="len:loop:loop5_6"/>

    <tendonpos tendon="loop:loop9_10" name="len:loop:loop9_10"/>

    <tendonpos tendon="loop:loop7_8" name="len:loop:loop7_8"/>

    <tendonpos tendon="loop:loop11_12" name="len:loop:loop11_12"/>
    <framepos objtype="xbody" objname="disk1" name="pos:disk1"/>
    <framequat objtype="xbody" objname="disk1" name="quat:disk1"/>
    <framepos objtype="xbody" objname="disk2" name="pos:disk2"/>
    <framequat objtype="xbody" objname="disk2" name="quat:disk2"/>
    <framepos objtype="xbody" objname="disk3" name="pos:disk3"/>
    <framequat objtype="xbody" objname="disk3" name="quat:disk3"/>
    <framepos objtype="xbody" objname="disk4" name="pos:disk4"/>
    <framequat objtype="xbody" objname="disk4" name="quat:disk4"/>
    <framepos objtype="xbody" objname="disk5" name="pos:disk5"/>
    <framequat objtype="xbody" objname="disk5" name="quat:disk5"/>
    <framepos objtype="xbody" objname="disk6" name="pos:disk6"/>
    <framequat objtype="xbody" objname="disk6" name="quat:disk6"/>
  </sensor>
</mujoco>
