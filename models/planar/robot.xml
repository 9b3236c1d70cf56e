<mujoco model="planar">
  <compiler angle="radian"/>

  <option timestep="0.001" gravity="0 0 0" integrator="discrete"/>

  <worldbody>
    <body name="mount">
      <geom name="base_plate" size="0.08 0.001" pos="0 0 -0.001" type="cylinder" contype="0" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="0"/>
      <geom name="rod_base" size="0.002 0.0015" pos="0 0 0.0015" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
      <site name="s@0" size="0.001"/>
      <site name="string1@0" size="0.0015" pos="0.06 0 0"/>
      <site name="string2@0" size="0.0015" pos="-0.06 0 0"/>
      <site name="tendon@0" size="0.0015" pos="0.075 0 0"/>
      <body name="link0" pos="0 0 0.003">
        <joint name="j0y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
        <geom name="rod0" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
        <body name="link1" pos="0 0 0.006">
          <joint name="j1y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
          <geom name="rod1" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
          <body name="link2" pos="0 0 0.006">
            <joint name="j2y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
            <geom name="rod2" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
            <body name="link3" pos="0 0 0.006">
              <joint name="j3y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
              <geom name="rod3" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
              <body name="link4" pos="0 0 0.006">
                <joint name="j4y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                <geom name="rod4" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                <body name="link5" pos="0 0 0.006">
                  <joint name="j5y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                  <geom name="rod5" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                  <body name="link6" pos="0 0 0.006">
                    <joint name="j6y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                    <geom name="rod6" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                    <body name="link7" pos="0 0 0.006">
                      <joint name="j7y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                      <geom name="rod7" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                      <body name="link8" pos="0 0 0.006">
                        <joint name="j8y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                        <geom name="rod8" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                        <body name="link9" pos="0 0 0.006">
                          <joint name="j9y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                          <geom name="rod9" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                          <body name="link10" pos="0 0 0.006">
                            <joint name="j10y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                            <geom name="rod10" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                            <body name="link11" pos="0 0 0.006">
                              <joint name="j11y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                              <geom name="rod11" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                              <body name="link12" pos="0 0 0.006">
                                <joint name="j12y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                <geom name="rod12" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                <body name="link13" pos="0 0 0.006">
                                  <joint name="j13y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                  <geom name="rod13" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                  <body name="link14" pos="0 0 0.006">
                                    <joint name="j14y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                    <geom name="rod14" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                    <body name="link15" pos="0 0 0.006">
                                      <joint name="j15y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                      <geom name="rod15" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                      <body name="link16" pos="0 0 0.006">
                                        <joint name="j16y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                        <geom name="rod16" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                        <body name="link17" pos="0 0 0.006">
                                          <joint name="j17y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                          <geom name="rod17" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                          <body name="link18" pos="0 0 0.006">
                                            <joint name="j18y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                            <geom name="rod18" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                            <body name="link19" pos="0 0 0.006">
                                              <joint name="j19y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                              <geom name="rod19" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                              <body name="link20" pos="0 0 0.006">
                                                <joint name="j20y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                <geom name="rod20" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                <body name="link21" pos="0 0 0.006">
                                                  <joint name="j21y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                  <geom name="rod21" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                  <body name="link22" pos="0 0 0.006">
                                                    <joint name="j22y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                    <geom name="rod22" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                    <body name="link23" pos="0 0 0.006">
                                                      <joint name="j23y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                      <geom name="rod23" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                      <body name="link24" pos="0 0 0.006">
                                                        <joint name="j24y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                        <geom name="rod24" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                        <body name="link25" pos="0 0 0.006">
                                                          <joint name="j25y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                          <geom name="rod25" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                          <body name="link26" pos="0 0 0.006">
                                                            <joint name="j26y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                            <geom name="rod26" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                            <body name="link27" pos="0 0 0.006">
                                                              <joint name="j27y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                              <geom name="rod27" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                              <body name="link28" pos="0 0 0.006">
                                                                <joint name="j28y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                <geom name="rod28" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                <body name="link29" pos="0 0 0.006">
                                                                  <joint name="j29y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                  <geom name="rod29" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                  <body name="link30" pos="0 0 0.006">
                                                                    <joint name="j30y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                    <geom name="rod30" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                    <body name="link31" pos="0 0 0.006">
                                                                      <joint name="j31y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                      <geom name="rod31" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                      <body name="link32" pos="0 0 0.006">
                                                                        <joint name="j32y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                        <geom name="rod32" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                        <body name="link33" pos="0 0 0.006">
                                                                          <joint name="j33y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                          <geom name="rod33" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                          <body name="link34" pos="0 0 0.006">
                                                                            <joint name="j34y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                            <geom name="rod34" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                            <body name="link35" pos="0 0 0.006">
                                                                              <joint name="j35y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                              <geom name="rod35" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                              <body name="link36" pos="0 0 0.006">
                                                                                <joint name="j36y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                <geom name="rod36" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                <body name="link37" pos="0 0 0.006">
                                                                                  <joint name="j37y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                  <geom name="rod37" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                  <body name="link38" pos="0 0 0.006">
                                                                                    <joint name="j38y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                    <geom name="rod38" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                    <body name="link39" pos="0 0 0.006">
                                                                                      <joint name="j39y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                      <geom name="rod39" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                      <body name="link40" pos="0 0 0.006">
                                                                                        <joint name="j40y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                        <geom name="rod40" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                        <body name="link41" pos="0 0 0.006">
                                                                                          <joint name="j41y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                          <geom name="rod41" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                          <body name="link42" pos="0 0 0.006">
                                                                                            <joint name="j42y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                            <geom name="rod42" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                            <body name="link43" pos="0 0 0.006">
                                                                                              <joint name="j43y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                              <geom name="rod43" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                              <body name="link44" pos="0 0 0.006">
                                                                                                <joint name="j44y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                                <geom name="rod44" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                <body name="link45" pos="0 0 0.006">
                                                                                                  <joint name="j45y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                                  <geom name="rod45" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                  <body name="link46" pos="0 0 0.006">
                                                                                                    <joint name="j46y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                                    <geom name="rod46" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                    <body name="link47" pos="0 0 0.006">
                                                                                                      <joint name="j47y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                                      <geom name="rod47" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                      <body name="link48" pos="0 0 0.006">
                                                                                                        <joint name="j48y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                                        <geom name="rod48" size="0.002 0.003" pos="0 0 0.003" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                        <body name="link49" pos="0 0 0.006">
                                                                                                          <joint name="j49y" stiffness="157.08" damping="3.14159" axis="0 1 0"/>
                                                                                                          <geom name="rod49" size="0.002 0.0015" pos="0 0 0.0015" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                          <body name="disk10" pos="0 0 0.003">
                                                                                                            <geom name="disk10_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                                                                            <site name="s@10" size="0.001"/>
                                                                                                            <site name="tendon@10" size="0.0015" pos="0.075 0 0"/>
                                                                                                          </body>
                                                                                                        </body>
                                                                                                      </body>
                                                                                                    </body>
                                                                                                  </body>
                                                                                                </body>
                                                                                                <body name="disk9" pos="0 0 0.003">
                                                                                                  <geom name="disk9_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                                                                  <site name="s@9" size="0.001"/>
                                                                                                  <site name="tendon@9" size="0.0015" pos="0.075 0 0"/>
                                                                                                </body>
                                                                                              </body>
                                                                                            </body>
                                                                                          </body>
                                                                                        </body>
                                                                                      </body>
                                                                                      <body name="disk8" pos="0 0 0.003">
                                                                                        <geom name="disk8_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                                                        <site name="s@8" size="0.001"/>
                                                                                        <site name="tendon@8" size="0.0015" pos="0.075 0 0"/>
                                                                                      </body>
                                                                                    </body>
                                                                                  </body>
                                                                                </body>
                                                                              </body>
                                                                            </body>
                                                                            <body name="disk7" pos="0 0 0.003">
                                                                              <geom name="disk7_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                                              <site name="s@7" size="0.001"/>
                                                                              <site name="string2@7" size="0.0015" pos="-0.06 0 0"/>
                                                                              <site name="tendon@7" size="0.0015" pos="0.075 0 0"/>
                                                                            </body>
                                                                          </body>
                                                                        </body>
                                                                      </body>
                                                                    </body>
                                                                  </body>
                                                                  <body name="disk6" pos="0 0 0.003">
                                                                    <geom name="disk6_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                                    <site name="s@6" size="0.001"/>
                                                                    <site name="string2@6" size="0.0015" pos="-0.06 0 0"/>
                                                                    <site name="tendon@6" size="0.0015" pos="0.075 0 0"/>
                                                                  </body>
                                                                </body>
                                                              </body>
                                                            </body>
                                                          </body>
                                                        </body>
                                                        <body name="disk5" pos="0 0 0.003">
                                                          <geom name="disk5_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                          <site name="s@5" size="0.001"/>
                                                          <site name="string2@5" size="0.0015" pos="-0.06 0 0"/>
                                                          <site name="tendon@5" size="0.0015" pos="0.075 0 0"/>
                                                        </body>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                              <body name="disk4" pos="0 0 0.003">
                                                <geom name="disk4_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                                <site name="s@4" size="0.001"/>
                                                <site name="string2@4" size="0.0015" pos="-0.06 0 0"/>
                                                <site name="tendon@4" size="0.0015" pos="0.075 0 0"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                    <body name="disk3" pos="0 0 0.003">
                                      <geom name="disk3_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                                      <site name="s@3" size="0.001"/>
                                      <site name="string2@3" size="0.0015" pos="-0.06 0 0"/>
                                      <site name="tendon@3" size="0.0015" pos="0.075 0 0"/>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                          <body name="disk2" pos="0 0 0.003">
                            <geom name="disk2_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                            <site name="s@2" size="0.001"/>
                            <site name="string1@2" size="0.0015" pos="0.06 0 0"/>
                            <site name="string2@2" size="0.0015" pos="-0.06 0 0"/>
                            <site name="tendon@2" size="0.0015" pos="0.075 0 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
                <body name="disk1" pos="0 0 0.003">
                  <geom name="disk1_geom" size="0.08 0.001" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1240"/>
                  <site name="s@1" size="0.001"/>
                  <site name="string1@1" size="0.0015" pos="0.06 0 0"/>
                  <site name="string2@1" size="0.0015" pos="-0.06 0 0"/>
                  <site name="tendon@1" size="0.0015" pos="0.075 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="string1" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.06">
      <site site="string1@0"/>
      <site site="string1@1"/>
      <site site="string1@2"/>
    </spatial>
    <spatial name="string2" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.21">
      <site site="string2@0"/>
      <site site="string2@1"/>
      <site site="string2@2"/>
      <site site="string2@3"/>
      <site site="string2@4"/>
      <site site="string2@5"/>
      <site site="string2@6"/>
      <site site="string2@7"/>
    </spatial>
    <spatial name="tendon" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.3">
      <site site="tendon@0"/>
      <site site="tendon@1"/>
      <site site="tendon@2"/>
      <site site="tendon@3"/>
      <site site="tendon@4"/>
      <site site="tendon@5"/>
      <site site="tendon@6"/>
      <site site="tendon@7"/>
      <site site="tendon@8"/>
      <site site="tendon@9"/>
      <site site="tendon@10"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="spring:string1" tendon="string1" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string2" tendon="string2" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="motor:tendon" tendon="tendon" ctrlrange="0 300" ctrllimited="true" gear="-1"/>
  </actuator>

  <sensor>

    <tendonpos tendon="string1" name="len:string1"/>

    <tendonpos tendon="string2" name="len:string2"/>

    <tendonpos tendon="tendon" name="len:tendon"/>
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
    <framepos objtype="xbody" objname="disk7" name="pos:disk7"/>
    <framequat objtype="xbody" objname="disk7" name="quat:disk7"/>
    <framepos objtype="xbody" objname="disk8" name="pos:disk8"/>
    <framequat objtype="xbody" objname="disk8" name="quat:disk8"/>
    <framepos objtype="xbody" objname="disk9" name="pos:disk9"/>
    <framequat objtype="xbody" objname="disk9" name="quat:disk9"/>
    <framepos objtype="xbody" objname="disk10" name="pos:disk10"/>
    <framequat objtype="xbody" objname="disk10" name="quat:disk10"/>
  </sensor>
</mujoco>
