<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FullCarRide" instantiationToken="{17396e8b-0004-d537-1502-f6bf6835ee16}" description="7-DOF ride model of a car (body heave, pitch, roll; four wheels on tyres) on a two-track road (flat, bump, sine or ISO 8608), driven by four strut forces; integrated exactly" author="BS-EHSA project" version="0.1.0" generationTool="fmu_framework 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FullCarRide" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="FullCarRide" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="m_s" valueReference="0" description="Sprung (body) mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1200" min="0"/>
    <Float64 name="I_pitch" valueReference="1" description="Pitch moment of inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1800" min="0"/>
    <Float64 name="I_roll" valueReference="2" description="Roll moment of inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="450" min="0"/>
    <Float64 name="a" valueReference="3" description="Centre of gravity to front axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.2" min="0"/>
    <Float64 name="b" valueReference="4" description="Centre of gravity to rear axle (wheelbase a + b)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5" min="0"/>
    <Float64 name="track_front" valueReference="5" description="Front track width" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5" min="0"/>
    <Float64 name="track_rear" valueReference="6" description="Rear track width" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5" min="0"/>
    <Float64 name="m_u_front" valueReference="7" description="Unsprung mass of each front corner" causality="parameter" variability="fixed" initial="exact" unit="kg" start="40" min="0"/>
    <Float64 name="m_u_rear" valueReference="8" description="Unsprung mass of each rear corner" causality="parameter" variability="fixed" initial="exact" unit="kg" start="40" min="0"/>
    <Float64 name="k_t" valueReference="9" description="Tyre vertical stiffness (all four)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="200000" min="0"/>
    <Float64 name="c_t" valueReference="10" description="Tyre damping (all four; 0 for the Zuo-Zhang closed form)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="0" min="0"/>
    <Float64 name="k_s_front" valueReference="11" description="Passive spring in each front strut, beside F_strut (0 when the harvester brings its own spring)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="20000" min="0"/>
    <Float64 name="k_s_rear" valueReference="12" description="Passive spring in each rear strut, beside F_strut" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="20000" min="0"/>
    <Float64 name="c_s_front" valueReference="13" description="Passive damper in each front strut, beside F_strut (0 when the harvester damps)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1500" min="0"/>
    <Float64 name="c_s_rear" valueReference="14" description="Passive damper in each rear strut, beside F_strut" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1500" min="0"/>
    <Float64 name="speed" valueReference="15" description="Vehicle speed (72 km/h by default)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="20" min="0"/>
    <Float64 name="coherence_decay" valueReference="16" description="ISO 8608 tracks = 1: coherency exp(-coherence_decay n track_front) of the two tracks (0: identical tracks)" causality="parameter" variability="fixed" initial="exact" unit="1" start="2" min="0"/>
    <Float64 name="bump_height" valueReference="17" description="Height of the 1 - cos bump" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="bump_length" valueReference="18" description="Length of the bump" causality="parameter" variability="fixed" initial="exact" unit="m" start="2" min="0"/>
    <Float64 name="bump_position" valueReference="19" description="Distance from the front axle's start to the bump" causality="parameter" variability="fixed" initial="exact" unit="m" start="5" min="0"/>
    <Float64 name="sine_amplitude" valueReference="20" description="Amplitude of the sine road" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="sine_wavelength" valueReference="21" description="Wavelength of the sine road" causality="parameter" variability="fixed" initial="exact" unit="m" start="10" min="0"/>
    <Float64 name="iso_n_min" valueReference="22" description="Lowest spatial frequency of the ISO 8608 road, cycles/m" causality="parameter" variability="fixed" initial="exact" unit="1/m" start="0.011" min="0"/>
    <Float64 name="iso_n_max" valueReference="23" description="Highest spatial frequency of the ISO 8608 road, cycles/m" causality="parameter" variability="fixed" initial="exact" unit="1/m" start="2.83" min="0"/>
    <Int32 name="road" valueReference="24" description="Road: 0 flat, 1 bump, 2 sine, 3 ISO 8608 random (two tracks)" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="3"/>
    <Int32 name="road_class" valueReference="25" description="ISO 8608 class, 0 = A ... 7 = H (Gd(n0) = 16e-6 * 4^class m^3)" causality="parameter" variability="fixed" initial="exact" start="2" min="0" max="7"/>
    <Int32 name="seed" valueReference="26" description="Seed of the ISO 8608 road's random frequencies and phases" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="2147483647"/>
    <Int32 name="tracks" valueReference="27" description="ISO 8608 tracks: 0 independent, 1 coherent (coherence_decay)" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="1"/>
    <Int32 name="road_sides" valueReference="28" description="Tracks the bump or sine is on: 0 both, 1 left only, 2 right only" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="2"/>
    <Int32 name="iso_count" valueReference="29" description="Number of cosines of each ISO 8608 track" causality="parameter" variability="fixed" initial="exact" start="500" min="1" max="100000"/>
    <Float64 name="F_strut_fl" valueReference="30" description="Strut force on the front left hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F_strut_fr" valueReference="31" description="Strut force on the front right hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F_strut_rl" valueReference="32" description="Strut force on the rear left hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F_strut_rr" valueReference="33" description="Strut force on the rear right hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="heave" valueReference="34" description="Body heave at the centre of gravity, up" causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="heave_rate" valueReference="35" description="Rate of the heave" causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1" derivative="34"/>
    <Float64 name="heave_acc" valueReference="36" description="Acceleration of the heave" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="35"/>
    <Float64 name="pitch" valueReference="37" description="Body pitch, nose up" causality="output" variability="continuous" initial="calculated" unit="rad" nominal="0.001"/>
    <Float64 name="pitch_rate" valueReference="38" description="Rate of the pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.01" derivative="37"/>
    <Float64 name="pitch_acc" valueReference="39" description="Acceleration of the pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s2" derivative="38"/>
    <Float64 name="roll" valueReference="40" description="Body roll, left side up" causality="output" variability="continuous" initial="calculated" unit="rad" nominal="0.001"/>
    <Float64 name="roll_rate" valueReference="41" description="Rate of the roll" causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="0.01" derivative="40"/>
    <Float64 name="roll_acc" valueReference="42" description="Acceleration of the roll" causality="output" variability="continuous" initial="calculated" unit="rad/s2" derivative="41"/>
    <Float64 name="y_hub_fl" valueReference="43" description="Hub displacement, front left (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="v_hub_fl" valueReference="44" description="Hub velocity, front left (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1" derivative="43"/>
    <Float64 name="a_hub_fl" valueReference="45" description="Hub acceleration, front left (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="44"/>
    <Float64 name="x_body_fl" valueReference="46" description="Displacement of the body corner above the front left wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_body_fl" valueReference="47" description="Velocity of the body corner, front left (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="a_body_fl" valueReference="48" description="Acceleration of the body corner, front left" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="stroke_fl" valueReference="49" description="Strut stroke, body corner minus hub, front left" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_stroke_fl" valueReference="50" description="Stroke velocity, front left" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="r_road_fl" valueReference="51" description="Road height under the front left tyre" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_tyre_fl" valueReference="52" description="Force of the road on the front left tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="y_hub_fr" valueReference="53" description="Hub displacement, front right (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="v_hub_fr" valueReference="54" description="Hub velocity, front right (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1" derivative="53"/>
    <Float64 name="a_hub_fr" valueReference="55" description="Hub acceleration, front right (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="54"/>
    <Float64 name="x_body_fr" valueReference="56" description="Displacement of the body corner above the front right wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_body_fr" valueReference="57" description="Velocity of the body corner, front right (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="a_body_fr" valueReference="58" description="Acceleration of the body corner, front right" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="stroke_fr" valueReference="59" description="Strut stroke, body corner minus hub, front right" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_stroke_fr" valueReference="60" description="Stroke velocity, front right" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="r_road_fr" valueReference="61" description="Road height under the front right tyre" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_tyre_fr" valueReference="62" description="Force of the road on the front right tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="y_hub_rl" valueReference="63" description="Hub displacement, rear left (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="v_hub_rl" valueReference="64" description="Hub velocity, rear left (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1" derivative="63"/>
    <Float64 name="a_hub_rl" valueReference="65" description="Hub acceleration, rear left (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="64"/>
    <Float64 name="x_body_rl" valueReference="66" description="Displacement of the body corner above the rear left wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_body_rl" valueReference="67" description="Velocity of the body corner, rear left (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="a_body_rl" valueReference="68" description="Acceleration of the body corner, rear left" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="stroke_rl" valueReference="69" description="Strut stroke, body corner minus hub, rear left" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_stroke_rl" valueReference="70" description="Stroke velocity, rear left" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="r_road_rl" valueReference="71" description="Road height under the rear left tyre" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_tyre_rl" valueReference="72" description="Force of the road on the rear left tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="y_hub_rr" valueReference="73" description="Hub displacement, rear right (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated" unit="m" nominal="0.01"/>
    <Float64 name="v_hub_rr" valueReference="74" description="Hub velocity, rear right (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated" unit="m/s" nominal="0.1" derivative="73"/>
    <Float64 name="a_hub_rr" valueReference="75" description="Hub acceleration, rear right (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated" unit="m/s2" derivative="74"/>
    <Float64 name="x_body_rr" valueReference="76" description="Displacement of the body corner above the rear right wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_body_rr" valueReference="77" description="Velocity of the body corner, rear right (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="a_body_rr" valueReference="78" description="Acceleration of the body corner, rear right" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="stroke_rr" valueReference="79" description="Strut stroke, body corner minus hub, rear right" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_stroke_rr" valueReference="80" description="Stroke velocity, rear right" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="r_road_rr" valueReference="81" description="Road height under the rear right tyre" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_tyre_rr" valueReference="82" description="Force of the road on the rear right tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="x_road" valueReference="83" description="Distance travelled by the front axle" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="heave_0" valueReference="84" description="Body heave at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="pitch_0" valueReference="85" description="Body pitch at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="roll_0" valueReference="86" description="Body roll at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="y_hub_fl_0" valueReference="87" description="Hub displacement, front left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="y_hub_fr_0" valueReference="88" description="Hub displacement, front right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="y_hub_rl_0" valueReference="89" description="Hub displacement, rear left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="y_hub_rr_0" valueReference="90" description="Hub displacement, rear right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="heave_rate_0" valueReference="91" description="Rate of the heave at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="pitch_rate_0" valueReference="92" description="Rate of the pitch at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="roll_rate_0" valueReference="93" description="Rate of the roll at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="v_hub_fl_0" valueReference="94" description="Hub velocity, front left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="v_hub_fr_0" valueReference="95" description="Hub velocity, front right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="v_hub_rl_0" valueReference="96" description="Hub velocity, rear left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="v_hub_rr_0" valueReference="97" description="Hub velocity, rear right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="time" valueReference="98" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="46" dependencies="34 37 40"/>
    <Output valueReference="47" dependencies="35 38 41"/>
    <Output valueReference="48" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="49" dependencies="34 37 40 43"/>
    <Output valueReference="50" dependencies="35 38 41 44"/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies="43 44"/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="56" dependencies="34 37 40"/>
    <Output valueReference="57" dependencies="35 38 41"/>
    <Output valueReference="58" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="59" dependencies="34 37 40 53"/>
    <Output valueReference="60" dependencies="35 38 41 54"/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies="53 54"/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="66" dependencies="34 37 40"/>
    <Output valueReference="67" dependencies="35 38 41"/>
    <Output valueReference="68" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="69" dependencies="34 37 40 63"/>
    <Output valueReference="70" dependencies="35 38 41 64"/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies="63 64"/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="76" dependencies="34 37 40"/>
    <Output valueReference="77" dependencies="35 38 41"/>
    <Output valueReference="78" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <Output valueReference="79" dependencies="34 37 40 73"/>
    <Output valueReference="80" dependencies="35 38 41 74"/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies="73 74"/>
    <Output valueReference="83" dependencies=""/>
    <ContinuousStateDerivative valueReference="35" dependencies="35"/>
    <ContinuousStateDerivative valueReference="36" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <ContinuousStateDerivative valueReference="38" dependencies="38"/>
    <ContinuousStateDerivative valueReference="39" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <ContinuousStateDerivative valueReference="41" dependencies="41"/>
    <ContinuousStateDerivative valueReference="42" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <ContinuousStateDerivative valueReference="44" dependencies="44"/>
    <ContinuousStateDerivative valueReference="45" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <ContinuousStateDerivative valueReference="54" dependencies="54"/>
    <ContinuousStateDerivative valueReference="55" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <ContinuousStateDerivative valueReference="64" dependencies="64"/>
    <ContinuousStateDerivative valueReference="65" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <ContinuousStateDerivative valueReference="74" dependencies="74"/>
    <ContinuousStateDerivative valueReference="75" dependencies="30 31 32 33 34 35 37 38 40 41 43 44 53 54 63 64 73 74"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
  </ModelStructure>
</fmiModelDescription>
