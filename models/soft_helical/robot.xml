<mujoco model="soft_helical">
  <compiler angle="radian"/>

  <option timestep="0.001" integrator="discrete"/>

  <worldbody>
    <body name="mount">
      <geom name="base_plate" size="0.0375 0.0025" pos="0 0 -0.0025" type="cylinder" contype="0" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="0"/>
      <geom name="rod_base" size="0.002 0.001465" pos="0 0 0.001465" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
      <site name="s@0" size="0.001"/>
      <site name="tendon1@0" size="0.0015" pos="0.03 0 0"/>
      <site name="tendon2@0" size="0.0015" pos="0 0.03 0"/>
      <site name="tendon3@0" size="0.0015" pos="-0.03 0 0"/>
      <site name="tendon4@0" size="0.0015" pos="0 -0.03 0"/>
      <site name="string1@0" size="0.0015" pos="0.0212132 0.0212132 0"/>
      <site name="string2@0" size="0.0015" pos="-0.0212132 0.0212132 0"/>
      <site name="string3@0" size="0.0015" pos="-0.0212132 -0.0212132 0"/>
      <site name="string4@0" size="0.0015" pos="0.0212132 -0.0212132 0"/>
      <body name="link0" pos="0 0 0.00293">
        <joint name="j0" type="ball" stiffness="597.692" damping="11.9538"/>
        <geom name="rod0" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
        <body name="link1" pos="0 0 0.00586">
          <joint name="j1" type="ball" stiffness="597.692" damping="11.9538"/>
          <geom name="rod1" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
          <body name="link2" pos="0 0 0.00586">
            <joint name="j2" type="ball" stiffness="597.692" damping="11.9538"/>
            <geom name="rod2" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
            <body name="link3" pos="0 0 0.00586">
              <joint name="j3" type="ball" stiffness="597.692" damping="11.9538"/>
              <geom name="rod3" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
              <body name="link4" pos="0 0 0.00586">
                <joint name="j4" type="ball" stiffness="597.692" damping="11.9538"/>
                <geom name="rod4" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                <body name="link5" pos="0 0 0.00586">
                  <joint name="j5" type="ball" stiffness="597.692" damping="11.9538"/>
                  <geom name="rod5" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                  <body name="link6" pos="0 0 0.00586">
                    <joint name="j6" type="ball" stiffness="597.692" damping="11.9538"/>
                    <geom name="rod6" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                    <body name="link7" pos="0 0 0.00586">
                      <joint name="j7" type="ball" stiffness="597.692" damping="11.9538"/>
                      <geom name="rod7" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                      <body name="link8" pos="0 0 0.00586">
                        <joint name="j8" type="ball" stiffness="597.692" damping="11.9538"/>
                        <geom name="rod8" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                        <body name="link9" pos="0 0 0.00586">
                          <joint name="j9" type="ball" stiffness="597.692" damping="11.9538"/>
                          <geom name="rod9" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                          <body name="link10" pos="0 0 0.00586">
                            <joint name="j10" type="ball" stiffness="597.692" damping="11.9538"/>
                            <geom name="rod10" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                            <body name="link11" pos="0 0 0.00586">
                              <joint name="j11" type="ball" stiffness="597.692" damping="11.9538"/>
                              <geom name="rod11" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                              <body name="link12" pos="0 0 0.00586">
                                <joint name="j12" type="ball" stiffness="597.692" damping="11.9538"/>
                                <geom name="rod12" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                <body name="link13" pos="0 0 0.00586">
                                  <joint name="j13" type="ball" stiffness="597.692" damping="11.9538"/>
                                  <geom name="rod13" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                  <body name="link14" pos="0 0 0.00586">
                                    <joint name="j14" type="ball" stiffness="597.692" damping="11.9538"/>
                                    <geom name="rod14" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                    <body name="link15" pos="0 0 0.00586">
                                      <joint name="j15" type="ball" stiffness="597.692" damping="11.9538"/>
                                      <geom name="rod15" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                      <body name="link16" pos="0 0 0.00586">
                                        <joint name="j16" type="ball" stiffness="597.692" damping="11.9538"/>
                                        <geom name="rod16" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                        <body name="link17" pos="0 0 0.00586">
                                          <joint name="j17" type="ball" stiffness="597.692" damping="11.9538"/>
                                          <geom name="rod17" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                          <body name="link18" pos="0 0 0.00586">
                                            <joint name="j18" type="ball" stiffness="597.692" damping="11.9538"/>
                                            <geom name="rod18" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                            <body name="link19" pos="0 0 0.00586">
                                              <joint name="j19" type="ball" stiffness="597.692" damping="11.9538"/>
                                              <geom name="rod19" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                              <body name="link20" pos="0 0 0.00586">
                                                <joint name="j20" type="ball" stiffness="597.692" damping="11.9538"/>
                                                <geom name="rod20" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                <body name="link21" pos="0 0 0.00586">
                                                  <joint name="j21" type="ball" stiffness="597.692" damping="11.9538"/>
                                                  <geom name="rod21" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                  <body name="link22" pos="0 0 0.00586">
                                                    <joint name="j22" type="ball" stiffness="597.692" damping="11.9538"/>
                                                    <geom name="rod22" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                    <body name="link23" pos="0 0 0.00586">
                                                      <joint name="j23" type="ball" stiffness="597.692" damping="11.9538"/>
                                                      <geom name="rod23" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                      <body name="link24" pos="0 0 0.00586">
                                                        <joint name="j24" type="ball" stiffness="597.692" damping="11.9538"/>
                                                        <geom name="rod24" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                        <body name="link25" pos="0 0 0.00586">
                                                          <joint name="j25" type="ball" stiffness="597.692" damping="11.9538"/>
                                                          <geom name="rod25" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                          <body name="link26" pos="0 0 0.00586">
                                                            <joint name="j26" type="ball" stiffness="597.692" damping="11.9538"/>
                                                            <geom name="rod26" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                            <body name="link27" pos="0 0 0.00586">
                                                              <joint name="j27" type="ball" stiffness="597.692" damping="11.9538"/>
                                                              <geom name="rod27" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                              <body name="link28" pos="0 0 0.00586">
                                                                <joint name="j28" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                <geom name="rod28" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                <body name="link29" pos="0 0 0.00586">
                                                                  <joint name="j29" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                  <geom name="rod29" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                  <body name="link30" pos="0 0 0.00586">
                                                                    <joint name="j30" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                    <geom name="rod30" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                    <body name="link31" pos="0 0 0.00586">
                                                                      <joint name="j31" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                      <geom name="rod31" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                      <body name="link32" pos="0 0 0.00586">
                                                                        <joint name="j32" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                        <geom name="rod32" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                        <body name="link33" pos="0 0 0.00586">
                                                                          <joint name="j33" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                          <geom name="rod33" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                          <body name="link34" pos="0 0 0.00586">
                                                                            <joint name="j34" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                            <geom name="rod34" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                            <body name="link35" pos="0 0 0.00586">
                                                                              <joint name="j35" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                              <geom name="rod35" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                              <body name="link36" pos="0 0 0.00586">
                                                                                <joint name="j36" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                <geom name="rod36" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                <body name="link37" pos="0 0 0.00586">
                                                                                  <joint name="j37" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                  <geom name="rod37" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                  <body name="link38" pos="0 0 0.00586">
                                                                                    <joint name="j38" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                    <geom name="rod38" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                    <body name="link39" pos="0 0 0.00586">
                                                                                      <joint name="j39" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                      <geom name="rod39" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                      <body name="link40" pos="0 0 0.00586">
                                                                                        <joint name="j40" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                        <geom name="rod40" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                        <body name="link41" pos="0 0 0.00586">
                                                                                          <joint name="j41" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                          <geom name="rod41" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                          <body name="link42" pos="0 0 0.00586">
                                                                                            <joint name="j42" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                            <geom name="rod42" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                            <body name="link43" pos="0 0 0.00586">
                                                                                              <joint name="j43" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                              <geom name="rod43" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                              <body name="link44" pos="0 0 0.00586">
                                                                                                <joint name="j44" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                                <geom name="rod44" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                <body name="link45" pos="0 0 0.00586">
                                                                                                  <joint name="j45" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                                  <geom name="rod45" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                  <body name="link46" pos="0 0 0.00586">
                                                                                                    <joint name="j46" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                                    <geom name="rod46" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                    <body name="link47" pos="0 0 0.00586">
                                                                                                      <joint name="j47" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                                      <geom name="rod47" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                      <body name="link48" pos="0 0 0.00586">
                                                                                                        <joint name="j48" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                                        <geom name="rod48" size="0.002 0.00293" pos="0 0 0.00293" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                        <body name="link49" pos="0 0 0.00586">
                                                                                                          <joint name="j49" type="ball" stiffness="597.692" damping="11.9538"/>
                                                                                                          <geom name="rod49" size="0.002 0.001465" pos="0 0 0.001465" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" rgba="0.75 0.75 0.78 1" density="6450"/>
                                                                                                          <body name="disk10" pos="0 0 0.00293">
                                                                                                            <geom name="disk10_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                                                                            <site name="s@10" size="0.001"/>
                                                                                                            <site name="tendon1@10" size="0.0015" pos="0.03 0 0"/>
                                                                                                            <site name="tendon2@10" size="0.0015" pos="0 0.03 0"/>
                                                                                                            <site name="string3@10" size="0.0015" pos="0.0277164 -0.0114805 0"/>
                                                                                                          </body>
                                                                                                        </body>
                                                                                                      </body>
                                                                                                    </body>
                                                                                                  </body>
                                                                                                </body>
                                                                                                <body name="disk9" pos="0 0 0.00293">
                                                                                                  <geom name="disk9_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                                                                  <site name="s@9" size="0.001"/>
                                                                                                  <site name="tendon1@9" size="0.0015" pos="0.03 0 0"/>
                                                                                                  <site name="tendon2@9" size="0.0015" pos="0 0.03 0"/>
                                                                                                  <site name="string3@9" size="0.0015" pos="0.0249441 -0.0166671 0"/>
                                                                                                </body>
                                                                                              </body>
                                                                                            </body>
                                                                                          </body>
                                                                                        </body>
                                                                                      </body>
                                                                                      <body name="disk8" pos="0 0 0.00293">
                                                                                        <geom name="disk8_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                                                        <site name="s@8" size="0.001"/>
                                                                                        <site name="tendon1@8" size="0.0015" pos="0.03 0 0"/>
                                                                                        <site name="tendon2@8" size="0.0015" pos="0 0.03 0"/>
                                                                                        <site name="string3@8" size="0.0015" pos="0.0212132 -0.0212132 0"/>
                                                                                      </body>
                                                                                    </body>
                                                                                  </body>
                                                                                </body>
                                                                              </body>
                                                                            </body>
                                                                            <body name="disk7" pos="0 0 0.00293">
                                                                              <geom name="disk7_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                                              <site name="s@7" size="0.001"/>
                                                                              <site name="tendon1@7" size="0.0015" pos="0.03 0 0"/>
                                                                              <site name="tendon2@7" size="0.0015" pos="0 0.03 0"/>
                                                                              <site name="tendon3@7" size="0.0015" pos="-0.03 0 0"/>
                                                                              <site name="tendon4@7" size="0.0015" pos="0 -0.03 0"/>
                                                                              <site name="string3@7" size="0.0015" pos="0.0166671 -0.0249441 0"/>
                                                                            </body>
                                                                          </body>
                                                                        </body>
                                                                      </body>
                                                                    </body>
                                                                  </body>
                                                                  <body name="disk6" pos="0 0 0.00293">
                                                                    <geom name="disk6_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                                    <site name="s@6" size="0.001"/>
                                                                    <site name="tendon1@6" size="0.0015" pos="0.03 0 0"/>
                                                                    <site name="tendon2@6" size="0.0015" pos="0 0.03 0"/>
                                                                    <site name="tendon3@6" size="0.0015" pos="-0.03 0 0"/>
                                                                    <site name="tendon4@6" size="0.0015" pos="0 -0.03 0"/>
                                                                    <site name="string3@6" size="0.0015" pos="0.0114805 -0.0277164 0"/>
                                                                  </body>
                                                                </body>
                                                              </body>
                                                            </body>
                                                          </body>
                                                        </body>
                                                        <body name="disk5" pos="0 0 0.00293">
                                                          <geom name="disk5_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                          <site name="s@5" size="0.001"/>
                                                          <site name="tendon1@5" size="0.0015" pos="0.03 0 0"/>
                                                          <site name="tendon2@5" size="0.0015" pos="0 0.03 0"/>
                                                          <site name="tendon3@5" size="0.0015" pos="-0.03 0 0"/>
                                                          <site name="tendon4@5" size="0.0015" pos="0 -0.03 0"/>
                                                          <site name="string3@5" size="0.0015" pos="0.00585271 -0.0294236 0"/>
                                                          <site name="string4@5" size="0.0015" pos="0.0294236 0.00585271 0"/>
                                                        </body>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                              <body name="disk4" pos="0 0 0.00293">
                                                <geom name="disk4_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                                <site name="s@4" size="0.001"/>
                                                <site name="tendon1@4" size="0.0015" pos="0.03 0 0"/>
                                                <site name="tendon2@4" size="0.0015" pos="0 0.03 0"/>
                                                <site name="tendon3@4" size="0.0015" pos="-0.03 0 0"/>
                                                <site name="tendon4@4" size="0.0015" pos="0 -0.03 0"/>
                                                <site name="string1@4" size="0.0015" pos="0 0.03 0"/>
                                                <site name="string2@4" size="0.0015" pos="-0.03 0 0"/>
                                                <site name="string3@4" size="0.0015" pos="0 -0.03 0"/>
                                                <site name="string4@4" size="0.0015" pos="0.03 0 0"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                    <body name="disk3" pos="0 0 0.00293">
                                      <geom name="disk3_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                                      <site name="s@3" size="0.001"/>
                                      <site name="tendon1@3" size="0.0015" pos="0.03 0 0"/>
                                      <site name="tendon2@3" size="0.0015" pos="0 0.03 0"/>
                                      <site name="tendon3@3" size="0.0015" pos="-0.03 0 0"/>
                                      <site name="tendon4@3" size="0.0015" pos="0 -0.03 0"/>
                                      <site name="string1@3" size="0.0015" pos="0.00585271 0.0294236 0"/>
                                      <site name="string2@3" size="0.0015" pos="-0.0294236 0.00585271 0"/>
                                      <site name="string3@3" size="0.0015" pos="-0.00585271 -0.0294236 0"/>
                                      <site name="string4@3" size="0.0015" pos="0.0294236 -0.00585271 0"/>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                          <body name="disk2" pos="0 0 0.00293">
                            <geom name="disk2_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                            <site name="s@2" size="0.001"/>
                            <site name="tendon1@2" size="0.0015" pos="0.03 0 0"/>
                            <site name="tendon2@2" size="0.0015" pos="0 0.03 0"/>
                            <site name="tendon3@2" size="0.0015" pos="-0.03 0 0"/>
                            <site name="tendon4@2" size="0.0015" pos="0 -0.03 0"/>
                            <site name="string1@2" size="0.0015" pos="0.0114805 0.0277164 0"/>
                            <site name="string2@2" size="0.0015" pos="-0.0277164 0.0114805 0"/>
                            <site name="string3@2" size="0.0015" pos="-0.0114805 -0.0277164 0"/>
                            <site name="string4@2" size="0.0015" pos="0.0277164 -0.0114805 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
                <body name="disk1" pos="0 0 0.00293">
                  <geom name="disk1_geom" size="0.0375 0.0025" type="cylinder" contype="2" conaffinity="0" rgba="0.27451 0.509804 0.862745 1" density="1500"/>
                  <site name="s@1" size="0.001"/>
                  <site name="tendon1@1" size="0.0015" pos="0.03 0 0"/>
                  <site name="tendon2@1" size="0.0015" pos="0 0.03 0"/>
                  <site name="tendon3@1" size="0.0015" pos="-0.03 0 0"/>
                  <site name="tendon4@1" size="0.0015" pos="0 -0.03 0"/>
                  <site name="string1@1" size="0.0015" pos="0.0166671 0.0249441 0"/>
                  <site name="string2@1" size="0.0015" pos="-0.0249441 0.0166671 0"/>
                  <site name="string3@1" size="0.0015" pos="-0.0166671 -0.0249441 0"/>
                  <site name="string4@1" size="0.0015" pos="0.0249441 -0.0166671 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="tendon1" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.293">
      <site site="tendon1@0"/>
      <site site="tendon1@1"/>
      <site site="tendon1@2"/>
      <site site="tendon1@3"/>
      <site site="tendon1@4"/>
      <site site="tendon1@5"/>
      <site site="tendon1@6"/>
      <site site="tendon1@7"/>
      <site site="tendon1@8"/>
      <site site="tendon1@9"/>
      <site site="tendon1@10"/>
    </spatial>
    <spatial name="tendon2" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.293">
      <site site="tendon2@0"/>
      <site site="tendon2@1"/>
      <site site="tendon2@2"/>
      <site site="tendon2@3"/>
      <site site="tendon2@4"/>
      <site site="tendon2@5"/>
      <site site="tendon2@6"/>
      <site site="tendon2@7"/>
      <site site="tendon2@8"/>
      <site site="tendon2@9"/>
      <site site="tendon2@10"/>
    </spatial>
    <spatial name="tendon3" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.2051">
      <site site="tendon3@0"/>
      <site site="tendon3@1"/>
      <site site="tendon3@2"/>
      <site site="tendon3@3"/>
      <site site="tendon3@4"/>
      <site site="tendon3@5"/>
      <site site="tendon3@6"/>
      <site site="tendon3@7"/>
    </spatial>
    <spatial name="tendon4" width="0.0012" rgba="0.156863 0.156863 0.156863 1" springlength="0.2051">
      <site site="tendon4@0"/>
      <site site="tendon4@1"/>
      <site site="tendon4@2"/>
      <site site="tendon4@3"/>
      <site site="tendon4@4"/>
      <site site="tendon4@5"/>
      <site site="tendon4@6"/>
      <site site="tendon4@7"/>
    </spatial>
    <spatial name="string1" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.119538">
      <site site="string1@0"/>
      <site site="string1@1"/>
      <site site="string1@2"/>
      <site site="string1@3"/>
      <site site="string1@4"/>
    </spatial>
    <spatial name="string2" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.119538">
      <site site="string2@0"/>
      <site site="string2@1"/>
      <site site="string2@2"/>
      <site site="string2@3"/>
      <site site="string2@4"/>
    </spatial>
    <spatial name="string3" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.298844">
      <site site="string3@0"/>
      <site site="string3@1"/>
      <site site="string3@2"/>
      <site site="string3@3"/>
      <site site="string3@4"/>
      <site site="string3@5"/>
      <site site="string3@6"/>
      <site site="string3@7"/>
      <site site="string3@8"/>
      <site site="string3@9"/>
      <site site="string3@10"/>
    </spatial>
    <spatial name="string4" width="0.0008" rgba="0.980392 0.666667 0.156863 1" springlength="0.149422">
      <site site="string4@0"/>
      <site site="string4@1"/>
      <site site="string4@2"/>
      <site site="string4@3"/>
      <site site="string4@4"/>
      <site site="string4@5"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="motor:tendon1" tendon="tendon1" ctrlrange="0 400" ctrllimited="true" gear="-1"/>
    <general name="motor:tendon2" tendon="tendon2" ctrlrange="0 400" ctrllimited="true" gear="-1"/>
    <general name="motor:tendon3" tendon="tendon3" ctrlrange="0 400" ctrllimited="true" gear="-1"/>
    <general name="motor:tendon4" tendon="tendon4" ctrlrange="0 400" ctrllimited="true" gear="-1"/>
    <general name="spring:string1" tendon="string1" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string2" tendon="string2" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string3" tendon="string3" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
    <general name="spring:string4" tendon="string4" ctrlrange="0 3.3" ctrllimited="true" gear="-1"/>
  </actuator>

  <sensor>

    <tendonpos tendon="tendon1" name="len:tendon1"/>

    <tendonpos tendon="tendon2" name="len:tendon2"/>

    <tendonpos tendon="tendon3" name="len:tendon3"/>

    <tendonpos tendon="tendon4" name="len:tendon4"/>

    <tendonpos tendon="string1" name="len:string1"/>

    <tendonpos tendon="string2" name="len:string2"/>

    <tendonpos tendon="string3" name="len:string3"/>

    <tendonpos tendon="string4" name="len:string4"/>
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
