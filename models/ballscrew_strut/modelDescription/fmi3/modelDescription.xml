<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BallScrewStrut" instantiationToken="{9567295e-5757-e093-1c78-644b9c19a304}" description="The BS-EHSA as a two-terminal strut between a body corner and a hub (no sprung mass inside): strut force and harvested energy from the motion of both ends, exact over a step" author="BS-EHSA project" version="0.1.0" generationTool="fmu_framework 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="BallScrewStrut" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="V.s/rad">
      <BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="k" valueReference="0" description="Total spring constant (Table 1: soft 10795, hard 73320)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="73320" min="0"/>
    <Float64 name="k_t" valueReference="1" description="Torque constant of the DC motor" causality="parameter" variability="fixed" initial="exact" unit="N.m/A" start="0.17" min="0"/>
    <Float64 name="k_e" valueReference="2" description="Back-EMF coefficient of the DC motor" causality="parameter" variability="fixed" initial="exact" unit="V.s/rad" start="0.17" min="0"/>
    <Float64 name="R_int" valueReference="3" description="Internal resistance of the DC motor" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="10.2" min="0"/>
    <Float64 name="J_m" valueReference="4" description="Rotor inertia of the DC motor" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000012" min="0"/>
    <Float64 name="J_g" valueReference="5" description="Rotor inertia of the gearhead" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.00000176" min="0"/>
    <Float64 name="J_b" valueReference="6" description="Rotor inertia of the ball screw" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.0001248" min="0"/>
    <Float64 name="k_g" valueReference="7" description="Gear ratio of the gearhead" causality="parameter" variability="fixed" initial="exact" unit="1" start="12" min="0"/>
    <Float64 name="eta_g" valueReference="8" description="Efficiency of the gearhead, in (0, 1]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.83" min="0" max="1"/>
    <Float64 name="lead" valueReference="9" description="Lead of the ball screw per revolution (d = lead / 2 pi)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.06" min="0"/>
    <Float64 name="eta_b" valueReference="10" description="Efficiency of the ball screw, in (0, 1]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.95" min="0" max="1"/>
    <Float64 name="x_top" valueReference="11" description="Absolute position of the top end, positive up: the body corner (FullCarRide.x_body_*, v_body_*, a_body_*)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="v_top" valueReference="12" description="Absolute velocity of the top end, positive up: the body corner (FullCarRide.x_body_*, v_body_*, a_body_*)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="a_top" valueReference="13" description="Absolute acceleration of the top end, positive up: the body corner (FullCarRide.x_body_*, v_body_*, a_body_*)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="x_bottom" valueReference="14" description="Absolute position of the bottom end, positive up: the hub (FullCarRide.y_hub_*, v_hub_*, a_hub_*)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="v_bottom" valueReference="15" description="Absolute velocity of the bottom end, positive up: the hub (FullCarRide.y_hub_*, v_hub_*, a_hub_*)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="a_bottom" valueReference="16" description="Absolute acceleration of the bottom end, positive up: the hub (FullCarRide.y_hub_*, v_hub_*, a_hub_*)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="R_load" valueReference="17" description="External load resistance (SkyhookController.R_load or a constant); held over a step" causality="input" variability="discrete" unit="Ohm" start="490" min="0"/>
    <Float64 name="F_strut" valueReference="18" description="Strut force k z + c_eq z' + b z'' on the bottom end, positive up (in tension); its reaction acts down on the top end. Connect to FullCarRide.F_strut_*" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="stroke" valueReference="19" description="Stroke z = x_top - x_bottom (from the ends' static equilibrium)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_stroke" valueReference="20" description="Stroke velocity v_top - v_bottom" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="a_stroke" valueReference="21" description="Stroke acceleration a_top - a_bottom" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="I" valueReference="22" description="Generator current, V_emf / (R_int + R_load) (Eq. 1)" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="P_load" valueReference="23" description="Power into the load, I^2 R_load" causality="output" variability="continuous" initial="calculated" unit="W"/>
    <Float64 name="P_int" valueReference="24" description="Power lost in the internal resistance, I^2 R_int" causality="output" variability="continuous" initial="calculated" unit="W"/>
    <Float64 name="E_load" valueReference="25" description="Energy delivered to the load since the start, integrated exactly over each step" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="E_int" valueReference="26" description="Energy lost in the internal resistance since the start" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="c_eq" valueReference="27" description="Equivalent damping at R_load (Eq. 8)" causality="output" variability="discrete" initial="calculated" unit="N.s/m"/>
    <Float64 name="b" valueReference="28" description="Inertance of the rotating parts at the stroke (Eq. 7 less the sprung mass)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="time" valueReference="29" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="18" dependencies="11 12 13 14 15 16 17"/>
    <Output valueReference="19" dependencies="11 14"/>
    <Output valueReference="20" dependencies="12 15"/>
    <Output valueReference="21" dependencies="13 16"/>
    <Output valueReference="22" dependencies="12 15 17"/>
    <Output valueReference="23" dependencies="12 15 17"/>
    <Output valueReference="24" dependencies="12 15 17"/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
  </ModelStructure>
</fmiModelDescription>
