<?xml version="1.0" encoding="UTF-8"?>
<!-- OSP interface description (OSP-IS 1.0) of SftTunnel, generated from the port
     contract (harness/sft_harness/ports.py) by sft_harness.ssp.osp_model_description:
     the tunnel contacts contact[j] as typed groups. Per contact, <name>.vertical is the
     vertical force Fz (+ downward, on the rail) with the rail displacement z it works
     through (+ up), <name>.vertical.rate its rate vz along the path; likewise lateral
     (Fy, y, vy, + towards +y); <name>.position and <name>.speed the contact's x and vx.
     Connect wheel[k].<group> of a vehicle to contact[j].<group> of the tunnel, each
     group once (docs/interop.md). -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1" />
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1" />
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <Torque name="monitor[1].moments">
      <Variable ref="monitor[1].M_y" unit="N.m" />
      <Variable ref="monitor[1].M_z" unit="N.m" />
      <Variable ref="monitor[1].torque" unit="N.m" />
    </Torque>
    <Torque name="monitor[2].moments">
      <Variable ref="monitor[2].M_y" unit="N.m" />
      <Variable ref="monitor[2].M_z" unit="N.m" />
      <Variable ref="monitor[2].torque" unit="N.m" />
    </Torque>
    <Torque name="monitor[3].moments">
      <Variable ref="monitor[3].M_y" unit="N.m" />
      <Variable ref="monitor[3].M_z" unit="N.m" />
      <Variable ref="monitor[3].torque" unit="N.m" />
    </Torque>
    <LinearVelocity name="contact[1].speed">
      <Variable ref="contact[1].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[1].vertical.rate">
      <Variable ref="contact[1].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[1].lateral.rate">
      <Variable ref="contact[1].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[2].speed">
      <Variable ref="contact[2].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[2].vertical.rate">
      <Variable ref="contact[2].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[2].lateral.rate">
      <Variable ref="contact[2].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[3].speed">
      <Variable ref="contact[3].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[3].vertical.rate">
      <Variable ref="contact[3].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[3].lateral.rate">
      <Variable ref="contact[3].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[4].speed">
      <Variable ref="contact[4].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[4].vertical.rate">
      <Variable ref="contact[4].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[4].lateral.rate">
      <Variable ref="contact[4].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[5].speed">
      <Variable ref="contact[5].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[5].vertical.rate">
      <Variable ref="contact[5].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[5].lateral.rate">
      <Variable ref="contact[5].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[6].speed">
      <Variable ref="contact[6].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[6].vertical.rate">
      <Variable ref="contact[6].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[6].lateral.rate">
      <Variable ref="contact[6].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[7].speed">
      <Variable ref="contact[7].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[7].vertical.rate">
      <Variable ref="contact[7].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[7].lateral.rate">
      <Variable ref="contact[7].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[8].speed">
      <Variable ref="contact[8].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[8].vertical.rate">
      <Variable ref="contact[8].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[8].lateral.rate">
      <Variable ref="contact[8].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[9].speed">
      <Variable ref="contact[9].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[9].vertical.rate">
      <Variable ref="contact[9].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[9].lateral.rate">
      <Variable ref="contact[9].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[10].speed">
      <Variable ref="contact[10].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[10].vertical.rate">
      <Variable ref="contact[10].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[10].lateral.rate">
      <Variable ref="contact[10].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[11].speed">
      <Variable ref="contact[11].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[11].vertical.rate">
      <Variable ref="contact[11].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[11].lateral.rate">
      <Variable ref="contact[11].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[12].speed">
      <Variable ref="contact[12].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[12].vertical.rate">
      <Variable ref="contact[12].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[12].lateral.rate">
      <Variable ref="contact[12].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[13].speed">
      <Variable ref="contact[13].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[13].vertical.rate">
      <Variable ref="contact[13].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[13].lateral.rate">
      <Variable ref="contact[13].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[14].speed">
      <Variable ref="contact[14].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[14].vertical.rate">
      <Variable ref="contact[14].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[14].lateral.rate">
      <Variable ref="contact[14].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[15].speed">
      <Variable ref="contact[15].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[15].vertical.rate">
      <Variable ref="contact[15].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[15].lateral.rate">
      <Variable ref="contact[15].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[16].speed">
      <Variable ref="contact[16].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[16].vertical.rate">
      <Variable ref="contact[16].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[16].lateral.rate">
      <Variable ref="contact[16].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[17].speed">
      <Variable ref="contact[17].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[17].vertical.rate">
      <Variable ref="contact[17].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[17].lateral.rate">
      <Variable ref="contact[17].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[18].speed">
      <Variable ref="contact[18].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[18].vertical.rate">
      <Variable ref="contact[18].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[18].lateral.rate">
      <Variable ref="contact[18].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[19].speed">
      <Variable ref="contact[19].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[19].vertical.rate">
      <Variable ref="contact[19].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[19].lateral.rate">
      <Variable ref="contact[19].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[20].speed">
      <Variable ref="contact[20].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[20].vertical.rate">
      <Variable ref="contact[20].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[20].lateral.rate">
      <Variable ref="contact[20].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[21].speed">
      <Variable ref="contact[21].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[21].vertical.rate">
      <Variable ref="contact[21].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[21].lateral.rate">
      <Variable ref="contact[21].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[22].speed">
      <Variable ref="contact[22].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[22].vertical.rate">
      <Variable ref="contact[22].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[22].lateral.rate">
      <Variable ref="contact[22].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[23].speed">
      <Variable ref="contact[23].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[23].vertical.rate">
      <Variable ref="contact[23].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[23].lateral.rate">
      <Variable ref="contact[23].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[24].speed">
      <Variable ref="contact[24].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[24].vertical.rate">
      <Variable ref="contact[24].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[24].lateral.rate">
      <Variable ref="contact[24].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[25].speed">
      <Variable ref="contact[25].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[25].vertical.rate">
      <Variable ref="contact[25].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[25].lateral.rate">
      <Variable ref="contact[25].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[26].speed">
      <Variable ref="contact[26].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[26].vertical.rate">
      <Variable ref="contact[26].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[26].lateral.rate">
      <Variable ref="contact[26].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[27].speed">
      <Variable ref="contact[27].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[27].vertical.rate">
      <Variable ref="contact[27].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[27].lateral.rate">
      <Variable ref="contact[27].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[28].speed">
      <Variable ref="contact[28].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[28].vertical.rate">
      <Variable ref="contact[28].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[28].lateral.rate">
      <Variable ref="contact[28].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[29].speed">
      <Variable ref="contact[29].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[29].vertical.rate">
      <Variable ref="contact[29].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[29].lateral.rate">
      <Variable ref="contact[29].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[30].speed">
      <Variable ref="contact[30].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[30].vertical.rate">
      <Variable ref="contact[30].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[30].lateral.rate">
      <Variable ref="contact[30].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[31].speed">
      <Variable ref="contact[31].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[31].vertical.rate">
      <Variable ref="contact[31].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[31].lateral.rate">
      <Variable ref="contact[31].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[32].speed">
      <Variable ref="contact[32].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[32].vertical.rate">
      <Variable ref="contact[32].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="contact[32].lateral.rate">
      <Variable ref="contact[32].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="monitor[1].velocity">
      <Variable ref="monitor[1].v_y" unit="m/s" />
      <Variable ref="monitor[1].v_z" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="monitor[2].velocity">
      <Variable ref="monitor[2].v_y" unit="m/s" />
      <Variable ref="monitor[2].v_z" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="monitor[3].velocity">
      <Variable ref="monitor[3].v_y" unit="m/s" />
      <Variable ref="monitor[3].v_z" unit="m/s" />
    </LinearVelocity>
    <AngularVelocity name="monitor[1].twist_rate">
      <Variable ref="monitor[1].v_phi" unit="rad/s" />
    </AngularVelocity>
    <AngularVelocity name="monitor[2].twist_rate">
      <Variable ref="monitor[2].v_phi" unit="rad/s" />
    </AngularVelocity>
    <AngularVelocity name="monitor[3].twist_rate">
      <Variable ref="monitor[3].v_phi" unit="rad/s" />
    </AngularVelocity>
    <LinearDisplacement name="contact[1].position">
      <Variable ref="contact[1].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[2].position">
      <Variable ref="contact[2].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[3].position">
      <Variable ref="contact[3].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[4].position">
      <Variable ref="contact[4].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[5].position">
      <Variable ref="contact[5].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[6].position">
      <Variable ref="contact[6].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[7].position">
      <Variable ref="contact[7].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[8].position">
      <Variable ref="contact[8].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[9].position">
      <Variable ref="contact[9].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[10].position">
      <Variable ref="contact[10].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[11].position">
      <Variable ref="contact[11].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[12].position">
      <Variable ref="contact[12].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[13].position">
      <Variable ref="contact[13].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[14].position">
      <Variable ref="contact[14].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[15].position">
      <Variable ref="contact[15].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[16].position">
      <Variable ref="contact[16].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[17].position">
      <Variable ref="contact[17].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[18].position">
      <Variable ref="contact[18].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[19].position">
      <Variable ref="contact[19].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[20].position">
      <Variable ref="contact[20].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[21].position">
      <Variable ref="contact[21].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[22].position">
      <Variable ref="contact[22].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[23].position">
      <Variable ref="contact[23].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[24].position">
      <Variable ref="contact[24].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[25].position">
      <Variable ref="contact[25].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[26].position">
      <Variable ref="contact[26].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[27].position">
      <Variable ref="contact[27].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[28].position">
      <Variable ref="contact[28].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[29].position">
      <Variable ref="contact[29].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[30].position">
      <Variable ref="contact[30].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[31].position">
      <Variable ref="contact[31].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="contact[32].position">
      <Variable ref="contact[32].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="monitor[1].displacement">
      <Variable ref="monitor[1].w_y" unit="m" />
      <Variable ref="monitor[1].w_z" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="monitor[2].displacement">
      <Variable ref="monitor[2].w_y" unit="m" />
      <Variable ref="monitor[2].w_z" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="monitor[3].displacement">
      <Variable ref="monitor[3].w_y" unit="m" />
      <Variable ref="monitor[3].w_z" unit="m" />
    </LinearDisplacement>
    <AngularDisplacement name="monitor[1].twist">
      <Variable ref="monitor[1].phi" unit="rad" />
    </AngularDisplacement>
    <AngularDisplacement name="monitor[2].twist">
      <Variable ref="monitor[2].phi" unit="rad" />
    </AngularDisplacement>
    <AngularDisplacement name="monitor[3].twist">
      <Variable ref="monitor[3].phi" unit="rad" />
    </AngularDisplacement>
    <LinearAcceleration name="monitor[1].acceleration">
      <Variable ref="monitor[1].a_y" unit="m/s2" />
      <Variable ref="monitor[1].a_z" unit="m/s2" />
    </LinearAcceleration>
    <LinearAcceleration name="monitor[2].acceleration">
      <Variable ref="monitor[2].a_y" unit="m/s2" />
      <Variable ref="monitor[2].a_z" unit="m/s2" />
    </LinearAcceleration>
    <LinearAcceleration name="monitor[3].acceleration">
      <Variable ref="monitor[3].a_y" unit="m/s2" />
      <Variable ref="monitor[3].a_z" unit="m/s2" />
    </LinearAcceleration>
    <AngularAcceleration name="monitor[1].twist_acceleration">
      <Variable ref="monitor[1].a_phi" unit="rad/s2" />
    </AngularAcceleration>
    <AngularAcceleration name="monitor[2].twist_acceleration">
      <Variable ref="monitor[2].a_phi" unit="rad/s2" />
    </AngularAcceleration>
    <AngularAcceleration name="monitor[3].twist_acceleration">
      <Variable ref="monitor[3].a_phi" unit="rad/s2" />
    </AngularAcceleration>
    <LinearMechanicalQuasiPort name="contact[1].vertical">
      <Force name="contact[1].vertical.force">
        <Variable ref="contact[1].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[1].vertical.displacement">
        <Variable ref="contact[1].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[1].lateral">
      <Force name="contact[1].lateral.force">
        <Variable ref="contact[1].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[1].lateral.displacement">
        <Variable ref="contact[1].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[2].vertical">
      <Force name="contact[2].vertical.force">
        <Variable ref="contact[2].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[2].vertical.displacement">
        <Variable ref="contact[2].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[2].lateral">
      <Force name="contact[2].lateral.force">
        <Variable ref="contact[2].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[2].lateral.displacement">
        <Variable ref="contact[2].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[3].vertical">
      <Force name="contact[3].vertical.force">
        <Variable ref="contact[3].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[3].vertical.displacement">
        <Variable ref="contact[3].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[3].lateral">
      <Force name="contact[3].lateral.force">
        <Variable ref="contact[3].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[3].lateral.displacement">
        <Variable ref="contact[3].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[4].vertical">
      <Force name="contact[4].vertical.force">
        <Variable ref="contact[4].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[4].vertical.displacement">
        <Variable ref="contact[4].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[4].lateral">
      <Force name="contact[4].lateral.force">
        <Variable ref="contact[4].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[4].lateral.displacement">
        <Variable ref="contact[4].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[5].vertical">
      <Force name="contact[5].vertical.force">
        <Variable ref="contact[5].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[5].vertical.displacement">
        <Variable ref="contact[5].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[5].lateral">
      <Force name="contact[5].lateral.force">
        <Variable ref="contact[5].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[5].lateral.displacement">
        <Variable ref="contact[5].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[6].vertical">
      <Force name="contact[6].vertical.force">
        <Variable ref="contact[6].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[6].vertical.displacement">
        <Variable ref="contact[6].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[6].lateral">
      <Force name="contact[6].lateral.force">
        <Variable ref="contact[6].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[6].lateral.displacement">
        <Variable ref="contact[6].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[7].vertical">
      <Force name="contact[7].vertical.force">
        <Variable ref="contact[7].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[7].vertical.displacement">
        <Variable ref="contact[7].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[7].lateral">
      <Force name="contact[7].lateral.force">
        <Variable ref="contact[7].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[7].lateral.displacement">
        <Variable ref="contact[7].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[8].vertical">
      <Force name="contact[8].vertical.force">
        <Variable ref="contact[8].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[8].vertical.displacement">
        <Variable ref="contact[8].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[8].lateral">
      <Force name="contact[8].lateral.force">
        <Variable ref="contact[8].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[8].lateral.displacement">
        <Variable ref="contact[8].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[9].vertical">
      <Force name="contact[9].vertical.force">
        <Variable ref="contact[9].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[9].vertical.displacement">
        <Variable ref="contact[9].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[9].lateral">
      <Force name="contact[9].lateral.force">
        <Variable ref="contact[9].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[9].lateral.displacement">
        <Variable ref="contact[9].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[10].vertical">
      <Force name="contact[10].vertical.force">
        <Variable ref="contact[10].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[10].vertical.displacement">
        <Variable ref="contact[10].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[10].lateral">
      <Force name="contact[10].lateral.force">
        <Variable ref="contact[10].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[10].lateral.displacement">
        <Variable ref="contact[10].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[11].vertical">
      <Force name="contact[11].vertical.force">
        <Variable ref="contact[11].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[11].vertical.displacement">
        <Variable ref="contact[11].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[11].lateral">
      <Force name="contact[11].lateral.force">
        <Variable ref="contact[11].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[11].lateral.displacement">
        <Variable ref="contact[11].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[12].vertical">
      <Force name="contact[12].vertical.force">
        <Variable ref="contact[12].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[12].vertical.displacement">
        <Variable ref="contact[12].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[12].lateral">
      <Force name="contact[12].lateral.force">
        <Variable ref="contact[12].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[12].lateral.displacement">
        <Variable ref="contact[12].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[13].vertical">
      <Force name="contact[13].vertical.force">
        <Variable ref="contact[13].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[13].vertical.displacement">
        <Variable ref="contact[13].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[13].lateral">
      <Force name="contact[13].lateral.force">
        <Variable ref="contact[13].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[13].lateral.displacement">
        <Variable ref="contact[13].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[14].vertical">
      <Force name="contact[14].vertical.force">
        <Variable ref="contact[14].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[14].vertical.displacement">
        <Variable ref="contact[14].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[14].lateral">
      <Force name="contact[14].lateral.force">
        <Variable ref="contact[14].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[14].lateral.displacement">
        <Variable ref="contact[14].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[15].vertical">
      <Force name="contact[15].vertical.force">
        <Variable ref="contact[15].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[15].vertical.displacement">
        <Variable ref="contact[15].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[15].lateral">
      <Force name="contact[15].lateral.force">
        <Variable ref="contact[15].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[15].lateral.displacement">
        <Variable ref="contact[15].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[16].vertical">
      <Force name="contact[16].vertical.force">
        <Variable ref="contact[16].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[16].vertical.displacement">
        <Variable ref="contact[16].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[16].lateral">
      <Force name="contact[16].lateral.force">
        <Variable ref="contact[16].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[16].lateral.displacement">
        <Variable ref="contact[16].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[17].vertical">
      <Force name="contact[17].vertical.force">
        <Variable ref="contact[17].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[17].vertical.displacement">
        <Variable ref="contact[17].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[17].lateral">
      <Force name="contact[17].lateral.force">
        <Variable ref="contact[17].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[17].lateral.displacement">
        <Variable ref="contact[17].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[18].vertical">
      <Force name="contact[18].vertical.force">
        <Variable ref="contact[18].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[18].vertical.displacement">
        <Variable ref="contact[18].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[18].lateral">
      <Force name="contact[18].lateral.force">
        <Variable ref="contact[18].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[18].lateral.displacement">
        <Variable ref="contact[18].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[19].vertical">
      <Force name="contact[19].vertical.force">
        <Variable ref="contact[19].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[19].vertical.displacement">
        <Variable ref="contact[19].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[19].lateral">
      <Force name="contact[19].lateral.force">
        <Variable ref="contact[19].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[19].lateral.displacement">
        <Variable ref="contact[19].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[20].vertical">
      <Force name="contact[20].vertical.force">
        <Variable ref="contact[20].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[20].vertical.displacement">
        <Variable ref="contact[20].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[20].lateral">
      <Force name="contact[20].lateral.force">
        <Variable ref="contact[20].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[20].lateral.displacement">
        <Variable ref="contact[20].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[21].vertical">
      <Force name="contact[21].vertical.force">
        <Variable ref="contact[21].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[21].vertical.displacement">
        <Variable ref="contact[21].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[21].lateral">
      <Force name="contact[21].lateral.force">
        <Variable ref="contact[21].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[21].lateral.displacement">
        <Variable ref="contact[21].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[22].vertical">
      <Force name="contact[22].vertical.force">
        <Variable ref="contact[22].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[22].vertical.displacement">
        <Variable ref="contact[22].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[22].lateral">
      <Force name="contact[22].lateral.force">
        <Variable ref="contact[22].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[22].lateral.displacement">
        <Variable ref="contact[22].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[23].vertical">
      <Force name="contact[23].vertical.force">
        <Variable ref="contact[23].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[23].vertical.displacement">
        <Variable ref="contact[23].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[23].lateral">
      <Force name="contact[23].lateral.force">
        <Variable ref="contact[23].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[23].lateral.displacement">
        <Variable ref="contact[23].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[24].vertical">
      <Force name="contact[24].vertical.force">
        <Variable ref="contact[24].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[24].vertical.displacement">
        <Variable ref="contact[24].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[24].lateral">
      <Force name="contact[24].lateral.force">
        <Variable ref="contact[24].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[24].lateral.displacement">
        <Variable ref="contact[24].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[25].vertical">
      <Force name="contact[25].vertical.force">
        <Variable ref="contact[25].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[25].vertical.displacement">
        <Variable ref="contact[25].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[25].lateral">
      <Force name="contact[25].lateral.force">
        <Variable ref="contact[25].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[25].lateral.displacement">
        <Variable ref="contact[25].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[26].vertical">
      <Force name="contact[26].vertical.force">
        <Variable ref="contact[26].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[26].vertical.displacement">
        <Variable ref="contact[26].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[26].lateral">
      <Force name="contact[26].lateral.force">
        <Variable ref="contact[26].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[26].lateral.displacement">
        <Variable ref="contact[26].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[27].vertical">
      <Force name="contact[27].vertical.force">
        <Variable ref="contact[27].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[27].vertical.displacement">
        <Variable ref="contact[27].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[27].lateral">
      <Force name="contact[27].lateral.force">
        <Variable ref="contact[27].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[27].lateral.displacement">
        <Variable ref="contact[27].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[28].vertical">
      <Force name="contact[28].vertical.force">
        <Variable ref="contact[28].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[28].vertical.displacement">
        <Variable ref="contact[28].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[28].lateral">
      <Force name="contact[28].lateral.force">
        <Variable ref="contact[28].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[28].lateral.displacement">
        <Variable ref="contact[28].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[29].vertical">
      <Force name="contact[29].vertical.force">
        <Variable ref="contact[29].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[29].vertical.displacement">
        <Variable ref="contact[29].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[29].lateral">
      <Force name="contact[29].lateral.force">
        <Variable ref="contact[29].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[29].lateral.displacement">
        <Variable ref="contact[29].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[30].vertical">
      <Force name="contact[30].vertical.force">
        <Variable ref="contact[30].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[30].vertical.displacement">
        <Variable ref="contact[30].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[30].lateral">
      <Force name="contact[30].lateral.force">
        <Variable ref="contact[30].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[30].lateral.displacement">
        <Variable ref="contact[30].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[31].vertical">
      <Force name="contact[31].vertical.force">
        <Variable ref="contact[31].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[31].vertical.displacement">
        <Variable ref="contact[31].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[31].lateral">
      <Force name="contact[31].lateral.force">
        <Variable ref="contact[31].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[31].lateral.displacement">
        <Variable ref="contact[31].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[32].vertical">
      <Force name="contact[32].vertical.force">
        <Variable ref="contact[32].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="contact[32].vertical.displacement">
        <Variable ref="contact[32].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="contact[32].lateral">
      <Force name="contact[32].lateral.force">
        <Variable ref="contact[32].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="contact[32].lateral.displacement">
        <Variable ref="contact[32].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
  </VariableGroups>
</OspModelDescription>
