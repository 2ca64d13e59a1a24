<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BearingElement" guid="{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c02}" description="The same bearing as a force element for a host rotor model: journal motion in, bearing force out; housing and resonator simulated inside." version="0.1.0" license="MIT" generationTool="bearing-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="BearingElement" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m^n"/>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="0.000000001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="OuterRaceway">
      <Enumeration>
        <Item name="spherical" value="1" description="self-aligning spherical outer raceway"/>
        <Item name="groove" value="2" description="deep-groove outer raceway"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FaultLocation">
      <Enumeration>
        <Item name="none" value="0" description="healthy bearing"/>
        <Item name="outer_race" value="1" description="spall on the outer race"/>
        <Item name="inner_race" value="2" description="spall on the inner race"/>
        <Item name="ball" value="3" description="spall on one ball"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SpallProfile">
      <Enumeration>
        <Item name="rectangular" value="1" description="full effective depth across the spall, sharp edges (the chapter)"/>
        <Item name="ball_path" value="2" description="depth follows the ball over the edges"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="informational messages: initialization results, resets"/>
    <Category name="logStatusWarning" description="messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="messages of calls that return fmi2Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="0.0000005" stepSize="0.00001953125"/>
  <ModelVariables>
    <ScalarVariable name="bearing.n_balls" valueReference="1" description="number of balls N_b" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.pitch_diameter" valueReference="2" description="pitch diameter D_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.03444"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.ball_diameter" valueReference="3" description="ball diameter D_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.00712"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.contact_angle" valueReference="4" description="contact angle alpha" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.radial_clearance" valueReference="5" description="radial clearance per ball g (half the diametral clearance)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.inner_groove_curvature" valueReference="6" description="inner groove curvature ratio f_i = r_groove/D_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="1.0" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.outer_raceway" valueReference="7" description="outer raceway shape" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="OuterRaceway" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.outer_groove_curvature" valueReference="8" description="outer groove curvature ratio f_o (groove raceway only)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="1.0" start="0.53"/>
    </ScalarVariable>
    <ScalarVariable name="material.youngs_modulus" valueReference="9" description="Young's modulus of balls and races" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="208000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="material.poisson_ratio" valueReference="10" description="Poisson's ratio of balls and races" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.stiffness" valueReference="11" description="load-deflection constant K of Q = K delta^n; 0 = from geometry and material" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m^n" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.exponent" valueReference="12" description="load-deflection exponent n (1.5 for balls)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="outer.mass" valueReference="13" description="mass of outer race and housing m_o" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.043"/>
    </ScalarVariable>
    <ScalarVariable name="outer.stiffness" valueReference="14" description="housing support stiffness k_o" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" start="313000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="outer.damping" valueReference="15" description="housing support damping c_o" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="2210.7"/>
    </ScalarVariable>
    <ScalarVariable name="resonator.mass" valueReference="16" description="unit resonator mass m_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="resonator.stiffness" valueReference="17" description="resonator stiffness k_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" start="4535000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="resonator.damping" valueReference="18" description="resonator damping c_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="4812.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.location" valueReference="19" description="where the spall is" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FaultLocation" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.width" valueReference="20" description="circumferential spall width W" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="fault.depth" valueReference="21" description="spall depth D" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.00075"/>
    </ScalarVariable>
    <ScalarVariable name="fault.angle" valueReference="22" description="angle of the outer spall centre / of the inner spall centre at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="fault.ball" valueReference="23" description="the ball that carries a ball spall (1-based)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault.profile" valueReference="24" description="depth profile across the spall" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SpallProfile" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip.amplitude" valueReference="25" description="slip jitter amplitude phi_slip (redrawn on the unloaded side)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="slip.seed" valueReference="26" description="seed of the slip generator (ChaCha8)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.noise_rms" valueReference="27" description="RMS of Gaussian noise added to sensor.ax and sensor.ay at each communication point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.noise_seed" valueReference="28" description="seed of the sensor-noise generator" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rel_tol" valueReference="29" description="integrator relative tolerance (a tighter fmi2SetupExperiment tolerance is used instead)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="5e-7"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="30" description="largest integrator step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" start="1.953125e-5"/>
    </ScalarVariable>
    <ScalarVariable name="load.angle" valueReference="35" description="nominal load direction psi_W (load-zone centre; slip redrawn opposite it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="contact.stiffness_used" valueReference="50" description="the load-deflection constant K actually used" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m^n"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.speed" valueReference="100" description="shaft angular speed omega_s" causality="input" variability="continuous">
      <Real unit="rad/s" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="journal.x" valueReference="103" description="journal (inner race) position x at the communication point" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="journal.y" valueReference="104" description="journal (inner race) position y at the communication point" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="journal.vx" valueReference="105" description="journal velocity x, held over the communication step" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="journal.vy" valueReference="106" description="journal velocity y, held over the communication step" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="outer.x" valueReference="202" description="outer race (housing) displacement x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="outer.y" valueReference="203" description="outer race (housing) displacement y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="resonator.x" valueReference="204" description="resonator displacement x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="resonator.y" valueReference="205" description="resonator displacement y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.ax" valueReference="206" description="resonator acceleration x (sensor)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.ay" valueReference="207" description="resonator acceleration y (sensor, the chapter's accelerometer)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="contact.fx" valueReference="208" description="total force of the balls on the outer race, x" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.fy" valueReference="209" description="total force of the balls on the outer race, y" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.max_ball_load" valueReference="210" description="largest ball load" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact.loaded_balls" valueReference="211" description="number of balls in contact" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cage.angle" valueReference="212" description="cage angle, wrapped to [0, 2 pi)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="freq.ftf" valueReference="213" description="fundamental train frequency at the current speed" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="freq.bpfo" valueReference="214" description="ball pass frequency, outer race, at the current speed" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="freq.bpfi" valueReference="215" description="ball pass frequency, inner race, at the current speed" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="freq.bsf" valueReference="216" description="ball spin frequency at the current speed" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="journal.fx" valueReference="217" description="force of the bearing on the journal, x (= -contact.fx)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="journal.fy" valueReference="218" description="force of the bearing on the journal, y (= -contact.fy)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="journal.fx_mean" valueReference="222" description="journal.fx averaged over the last communication step: its impulse / step size (journal.fx at the start before the first step)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="journal.fy_mean" valueReference="223" description="journal.fy averaged over the last communication step: its impulse / step size (journal.fy at the start before the first step)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="45" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="46" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="47" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="54" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="32"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
