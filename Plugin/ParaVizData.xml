<ServerManagerConfiguration>
  <!-- ParaViz data: readers for molecular-dynamics output and the partition filter. Their
       outputs are spatially partitioned (one box per rank) and carry the decomposition metadata
       that the ParaViz Render View reads. See docs/data.md. -->
  <ProxyGroup name="sources">
    <SourceProxy name="ParaVizLAMMPSReader"
                 class="vtkParaVizLAMMPSReader"
                 label="ParaViz LAMMPS Reader">
      <Documentation long_help="Reads LAMMPS text dump files (atoms as points), partitioned one box per rank."
                     short_help="Read a LAMMPS text dump.">
        Reads LAMMPS text dumps (dump atom / dump custom): ITEM: TIMESTEP, NUMBER OF ATOMS,
        BOX BOUNDS (orthogonal or triclinic "xy xz yz"; the tilt is kept in field data
        LAMMPSTilt) and ATOMS with any column order. Positions come from x y z, else xu yu zu
        (unwrapped), else xs ys zs (scaled by the box, tilt included), else xsu ysu zsu. Every
        other column becomes a point array named after it (id and mol as id arrays; type, proc,
        ix, iy, iz as integers; element as atomic numbers; others as doubles). Each block is a
        time step whose time is the LAMMPS timestep number. In parallel every rank parses 1/P of
        the atom lines and one exchange leaves each rank with the atoms of its own box
        (FactorGrid(P) over the box bounds); atoms outside the box go to the nearest box. Every
        atom is a vertex cell, ready for Point Gaussian spheres. Every atom gets a sphere
        radius, the float point array radius (see the Atom Radius properties; the covalent
        radii of Cordero et al. 2008 by default), and the decomposition's ghost width is the
        largest radius. Malformed files give an error naming the file and line, and an empty
        output.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The LAMMPS text dump file (*.lammpstrj, *.dump, *.lammps). It is indexed once (all
          blocks and their atom-line offsets) and re-indexed when its size or time changes.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>
          The time steps of the file: the LAMMPS timestep numbers of its blocks (the block index
          when they do not increase).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="TypeElements"
                            command="SetTypeElements"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          The element of each atom type, as type:symbol pairs separated by blanks, commas or
          semicolons, e.g. "1:Al 2:O". Atoms whose element the file does not give (in an
          element column of symbols or an atomic_number column) take the element of their
          type, and with it the element's covalent radius.
          Empty (default): no type has an element. A pair that cannot be read ("1:Xx", "a:Al")
          is an error naming it; a type of the data that gets no element or radius falls to
          the default radius 1 with one warning naming the type.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TypeRadii"
                            command="SetTypeRadii"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Radius overrides, as key:radius pairs: the key is an atom type ("1:1.2 2:0.7") or an
          element symbol ("O:0.7", replacing that element's covalent radius); both kinds may be
          mixed. A type's entry wins over everything else (the file's radius column included).
          Radii must be positive numbers; anything else is an error naming the pair. Empty
          (default): the radius column of the file if it has one, else the covalent radii.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="RadiusScale"
                            command="SetRadiusScale"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Multiplies every radius (default 1). Must be positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Balance"
                         command="SetBalance"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform" />
          <Entry value="1" text="Slabs" />
          <Entry value="2" text="Bisection" />
        </EnumerationDomain>
        <Documentation>
          How the atoms are cut into the ranks' boxes as they are read. Uniform (default): a
          grid of equal boxes over the cell. Slabs: that grid with the same number of atoms in
          every slab along each axis. Bisection: a k-d tree with the same number of atoms on
          every rank (a nanoparticle or a slab in vacuum keeps every rank busy). The balanced
          cuts come from a sample of at most 262,144 of the step's atoms, recomputed per step.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReadAhead"
                         command="SetReadAhead"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="On" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>
          While a time step renders, every rank parses its share of the next one (the one
          before when you step backwards) on a thread of its own, and the next step's read
          starts from it: only the exchange of the atoms to their boxes is left. It changes when
          the work is done, never what is read: another step, a changed property or a changed
          file drop what was parsed ahead. It costs one step's share of memory per rank and pays
          only where that thread has a CPU the render leaves free. Automatic (default): on when
          a rank may run on at least 2 CPUs and on more CPUs than its node has ranks (not for
          ranks bound to one core each, nor for more ranks than cores). On: always (a rank bound
          to one core that renders on a GPU leaves that core free during the render). Off: never.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LastParseSeconds"
                            command="GetLastParseSeconds"
                            information_only="1"
                            panel_visibility="never">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The seconds the first rank's share of the last step read took to parse, wherever it
          was parsed (ahead, during the render before, or in the read).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LastReadAheadWaitSeconds"
                            command="GetLastReadAheadWaitSeconds"
                            information_only="1"
                            panel_visibility="never">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The seconds the first rank's read of the last step waited for the read-ahead to end
          (0 when it had ended or was not used).
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="StepsReadAhead"
                            command="GetStepsReadAhead"
                            information_only="1"
                            panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          The steps the first rank took from the read-ahead since the reader was made.
        </Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="File">
        <Property name="FileName" />
      </PropertyGroup>
      <PropertyGroup label="Atom Radius">
        <Property name="TypeElements" />
        <Property name="TypeRadii" />
        <Property name="RadiusScale" />
      </PropertyGroup>
      <PropertyGroup label="Decomposition">
        <Property name="Balance" />
      </PropertyGroup>
      <PropertyGroup label="Playback">
        <Property name="ReadAhead" />
      </PropertyGroup>
      <Hints>
        <ReaderFactory extensions="lammpstrj dump lammps lammpstrj.gz dump.gz lammps.gz"
                       file_description="LAMMPS Text Dump (ParaViz)" />
        <RepresentationType view="ParaVizRenderView" type="ParaViz Spheres" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="ParaVizXYZReader"
                 class="vtkParaVizXYZReader"
                 label="ParaViz XYZ Reader">
      <Documentation long_help="Reads XYZ and extended XYZ files (atoms as points), partitioned one box per rank."
                     short_help="Read an XYZ / extended XYZ file.">
        Reads XYZ files (count line, comment line, "species x y z [more]" lines; extra columns
        become arrays column5, column6, ...) and extended XYZ (Lattice="..." and
        Properties=species:S:1:pos:R:3:... in the comment line; R, I and L properties become
        arrays with their component counts). The species becomes the integer arrays type (1, 2,
        ... in order of first appearance) and atomic_number; field data ParaVizSpecies names the
        types. Each frame is a time step (Time= values when every frame has one, else the frame
        index). In parallel every rank parses 1/P of the atom lines and one exchange leaves
        each rank with the atoms of its box (FactorGrid(P) over the lattice cell's bounding box,
        or over the atoms' bounds without a lattice). Every atom gets a sphere radius, the
        float point array radius (see the Atom Radius properties; the covalent radii of
        Cordero et al. 2008 by default), and the decomposition's ghost width is the largest
        radius. Malformed files give an error naming the file and line, and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The XYZ or extended XYZ file (*.xyz, *.extxyz). It is indexed once (frames, their
          atom-line offsets and the species) and re-indexed when its size or time changes.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>
          The time steps of the file: the Time= values of the frames when all have one and they
          increase, else the frame indices 0, 1, 2, ...
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="TypeElements"
                            command="SetTypeElements"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          The element of each atom type, as type:symbol pairs separated by blanks, commas or
          semicolons, e.g. "1:Al 2:O" (the types are the species' numbers 1, 2, ... in order
          of first appearance). Atoms whose species is not an element symbol take the element
          of their type, and with it the element's covalent radius.
          Empty (default): no type has an element. A pair that cannot be read ("1:Xx", "a:Al")
          is an error naming it; a type of the data that gets no element or radius falls to
          the default radius 1 with one warning naming the type.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TypeRadii"
                            command="SetTypeRadii"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Radius overrides, as key:radius pairs: the key is an atom type ("1:1.2 2:0.7") or an
          element symbol ("O:0.7", replacing that element's covalent radius); both kinds may be
          mixed. A type's entry wins over everything else (the file's radius column included).
          Radii must be positive numbers; anything else is an error naming the pair. Empty
          (default): the radius column of the file if it has one, else the covalent radii.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="RadiusScale"
                            command="SetRadiusScale"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Multiplies every radius (default 1). Must be positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Balance"
                         command="SetBalance"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform" />
          <Entry value="1" text="Slabs" />
          <Entry value="2" text="Bisection" />
        </EnumerationDomain>
        <Documentation>
          How the atoms are cut into the ranks' boxes as they are read. Uniform (default): a
          grid of equal boxes over the cell. Slabs: that grid with the same number of atoms in
          every slab along each axis. Bisection: a k-d tree with the same number of atoms on
          every rank (a nanoparticle or a slab in vacuum keeps every rank busy). The balanced
          cuts come from a sample of at most 262,144 of the step's atoms, recomputed per step.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReadAhead"
                         command="SetReadAhead"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="On" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>
          While a time step renders, every rank parses its share of the next one (the one
          before when you step backwards) on a thread of its own, and the next step's read
          starts from it: only the exchange of the atoms to their boxes is left. It changes when
          the work is done, never what is read: another step, a changed property or a changed
          file drop what was parsed ahead. It costs one step's share of memory per rank and pays
          only where that thread has a CPU the render leaves free. Automatic (default): on when
          a rank may run on at least 2 CPUs and on more CPUs than its node has ranks (not for
          ranks bound to one core each, nor for more ranks than cores). On: always (a rank bound
          to one core that renders on a GPU leaves that core free during the render). Off: never.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LastParseSeconds"
                            command="GetLastParseSeconds"
                            information_only="1"
                            panel_visibility="never">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The seconds the first rank's share of the last step read took to parse, wherever it
          was parsed (ahead, during the render before, or in the read).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LastReadAheadWaitSeconds"
                            command="GetLastReadAheadWaitSeconds"
                            information_only="1"
                            panel_visibility="never">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The seconds the first rank's read of the last step waited for the read-ahead to end
          (0 when it had ended or was not used).
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="StepsReadAhead"
                            command="GetStepsReadAhead"
                            information_only="1"
                            panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          The steps the first rank took from the read-ahead since the reader was made.
        </Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="File">
        <Property name="FileName" />
      </PropertyGroup>
      <PropertyGroup label="Atom Radius">
        <Property name="TypeElements" />
        <Property name="TypeRadii" />
        <Property name="RadiusScale" />
      </PropertyGroup>
      <PropertyGroup label="Decomposition">
        <Property name="Balance" />
      </PropertyGroup>
      <PropertyGroup label="Playback">
        <Property name="ReadAhead" />
      </PropertyGroup>
    </SourceProxy>

    <!-- The XYZ reader as the reader factory knows it. ParaView 5.11's vtkSMReaderFactory keeps
         its readers in a std::map keyed by proxy name + group and takes, for a file, the first
         whose ReaderFactory hint matches and whose CanReadFile accepts it (OpenDataFile), or
         lists them in that order (the GUI's "Open Data With..." chooser, whose first entry is
         selected). *.xyz is also claimed by P3DReader (PLOT3D) and xyzreader, which accept every
         file; "AtomXYZReader" sorts before both, so an XYZ text file opens with this reader,
         while vtkParaVizXYZReader::CanReadFile refuses PLOT3D files, which go on to P3DReader.
         The label is the same, so paraview.simple's ParaVizXYZReader() creates this proxy; the
         properties come from "ParaVizXYZReader" above, the old name, kept for state files and
         without any Hints (the first Hints element is the one ParaView reads). -->
    <SourceProxy name="AtomXYZReader"
                 class="vtkParaVizXYZReader"
                 label="ParaViz XYZ Reader"
                 base_proxygroup="sources"
                 base_proxyname="ParaVizXYZReader">
      <Hints>
        <ReaderFactory extensions="xyz extxyz xyz.gz extxyz.gz"
                       file_description="XYZ / Extended XYZ (ParaViz)" />
        <RepresentationType view="ParaVizRenderView" type="ParaViz Spheres" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="ParaVizPartition"
                 class="vtkParaVizPartition"
                 label="ParaViz Partition">
      <Documentation long_help="Moves every point to the rank that owns its box on a Px x Py x Pz grid (for the ParaViz Render View)."
                     short_help="Spatially partition points one box per rank.">
        Spatially partitions point data for the ParaViz Render View: the domain is cut uniformly
        into GridDimensions boxes and box b = i + Px*(j + Py*k) is owned by MPI rank b. One
        all-to-all exchange runs when the input or a property changes, never per frame; data
        already partitioned that way is passed through without any exchange. Every point array is
        kept; the output has one vertex cell per point and carries the decomposition metadata
        (grid, this rank's box, cuts, ghost width). Points outside DomainBounds go to the nearest
        box; points with NaN coordinates are dropped (a warning gives the count).
      </Documentation>
      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>
          Point data to partition (any vtkPointSet: polydata, unstructured grid, ...). Only the
          points and their point arrays are used; cells are replaced by one vertex per point.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Balance"
                         command="SetBalance"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform" />
          <Entry value="1" text="Slabs" />
          <Entry value="2" text="Bisection" />
          <Entry value="3" text="Keep" />
        </EnumerationDomain>
        <Documentation>
          How the domain is cut. Uniform (default): a grid of equal boxes. Slabs: a grid whose
          cuts along each axis give every slab the same number of atoms (like LAMMPS balance
          shift). Bisection: a k-d tree with the same number of atoms on every rank, at any rank
          count (Grid Dimensions is then not used); a nanoparticle or a slab in vacuum keeps every
          rank busy. Keep: no atom moves; the boxes are recognised from the ranks' bounds (a grid,
          or a bisection such as the k-d tree of Redistribute DataSet) and only the ghost atoms
          travel; data with no such layout is redistributed by Bisection, with a warning. The
          balanced cuts come from a sample of at most 262,144 atoms; they are recomputed when
          the input changes, never when the camera moves.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GridDimensions"
                         command="SetGridDimensions"
                         number_of_elements="3"
                         default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0" />
        <Documentation>
          Number of boxes along x, y and z. 0 0 0 (default): automatic, the near-cubic
          factorisation of the number of ranks (4 ranks: 2x2x1, 8: 2x2x2). Otherwise three
          integers of at least 1 whose product equals the number of ranks; any other value is an
          error and the output is empty.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DomainBounds"
                            command="SetDomainBounds"
                            number_of_elements="6"
                            default_values="0 -1 0 -1 0 -1">
        <Documentation>
          The domain xmin xmax ymin ymax zmin zmax that is cut. When any min is not
          less than its max (default 0 -1 0 -1 0 -1) the global bounds of the input over all
          ranks are used, recomputed whenever the input changes. Points outside the domain go to
          the nearest box.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GhostWidth"
                            command="SetGhostWidth"
                            number_of_elements="1"
                            default_values="-1">
        <Documentation>
          How far a rank's spheres may reach beyond its box (the largest sphere radius), stored
          in the metadata for the view. Negative (default): the global maximum of a point array
          named "radius" if there is one, else 0.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Decomposition">
        <Property name="Balance" />
        <Property name="GridDimensions" />
        <Property name="DomainBounds" />
        <Property name="GhostWidth" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="ParaViz" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
