<?xml version="1.0" encoding="UTF-8"?>
<!-- OSP interface description (OSP-IS 1.0) of SftTrainCar, generated from the port
     contract (harness/sft_harness/ports.py) by sft_harness.ssp.osp_model_description:
     the vehicle wheels wheel[k] as typed groups. Per contact, <name>.vertical is the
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
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <LinearVelocity name="wheel[1].speed">
      <Variable ref="wheel[1].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[1].vertical.rate">
      <Variable ref="wheel[1].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[1].lateral.rate">
      <Variable ref="wheel[1].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[2].speed">
      <Variable ref="wheel[2].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[2].vertical.rate">
      <Variable ref="wheel[2].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[2].lateral.rate">
      <Variable ref="wheel[2].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[3].speed">
      <Variable ref="wheel[3].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[3].vertical.rate">
      <Variable ref="wheel[3].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[3].lateral.rate">
      <Variable ref="wheel[3].vy" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[4].speed">
      <Variable ref="wheel[4].vx" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[4].vertical.rate">
      <Variable ref="wheel[4].vz" unit="m/s" />
    </LinearVelocity>
    <LinearVelocity name="wheel[4].lateral.rate">
      <Variable ref="wheel[4].vy" unit="m/s" />
    </LinearVelocity>
    <LinearDisplacement name="wheel[1].position">
      <Variable ref="wheel[1].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="wheel[2].position">
      <Variable ref="wheel[2].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="wheel[3].position">
      <Variable ref="wheel[3].x" unit="m" />
    </LinearDisplacement>
    <LinearDisplacement name="wheel[4].position">
      <Variable ref="wheel[4].x" unit="m" />
    </LinearDisplacement>
    <LinearAcceleration name="body.acceleration">
      <Variable ref="body.az" unit="m/s2" />
      <Variable ref="body.ay" unit="m/s2" />
    </LinearAcceleration>
    <LinearAcceleration name="body.acceleration_front">
      <Variable ref="body.az_front" unit="m/s2" />
    </LinearAcceleration>
    <LinearAcceleration name="body.acceleration_rear">
      <Variable ref="body.az_rear" unit="m/s2" />
    </LinearAcceleration>
    <LinearMechanicalQuasiPort name="wheel[1].vertical">
      <Force name="wheel[1].vertical.force">
        <Variable ref="wheel[1].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[1].vertical.displacement">
        <Variable ref="wheel[1].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[1].lateral">
      <Force name="wheel[1].lateral.force">
        <Variable ref="wheel[1].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[1].lateral.displacement">
        <Variable ref="wheel[1].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[2].vertical">
      <Force name="wheel[2].vertical.force">
        <Variable ref="wheel[2].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[2].vertical.displacement">
        <Variable ref="wheel[2].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[2].lateral">
      <Force name="wheel[2].lateral.force">
        <Variable ref="wheel[2].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[2].lateral.displacement">
        <Variable ref="wheel[2].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[3].vertical">
      <Force name="wheel[3].vertical.force">
        <Variable ref="wheel[3].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[3].vertical.displacement">
        <Variable ref="wheel[3].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[3].lateral">
      <Force name="wheel[3].lateral.force">
        <Variable ref="wheel[3].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[3].lateral.displacement">
        <Variable ref="wheel[3].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[4].vertical">
      <Force name="wheel[4].vertical.force">
        <Variable ref="wheel[4].Fz" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[4].vertical.displacement">
        <Variable ref="wheel[4].z" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="wheel[4].lateral">
      <Force name="wheel[4].lateral.force">
        <Variable ref="wheel[4].Fy" unit="N" />
      </Force>
      <LinearDisplacement name="wheel[4].lateral.displacement">
        <Variable ref="wheel[4].y" unit="m" />
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
  </VariableGroups>
</OspModelDescription>
