<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <ParaVizRenderViewProxy name="ParaVizRenderView"
                            class="vtkParaVizRenderView"
                            label="ParaViz Render View"
                            processes="client|renderserver|dataserver"
                            base_proxygroup="views"
                            base_proxyname="RenderView">
      <Documentation long_help="Render View whose parallel compositing orders the ranks by visibility rank (ParaViz)."
                     short_help="Render View with visibility-rank compositing.">
        A full Render View whose parallel image compositing is done by ParaViz. With the
        default ParaViz compositor every rank renders its own box of particles and the color-only
        sub-images are merged in the order of their visibility rank: no depth buffer is read back
        or sent, and the points never move between ranks. The data must be spatially partitioned,
        one box per rank (ParaViz's partition filter and readers say so in their metadata;
        otherwise the boxes are inferred from the ranks' local bounds). If it is not, the view
        warns once and composites with IceT. Needs the ParaViz plugin on client and server.
      </Documentation>
      <IntVectorProperty name="Compositor"
                         command="SetCompositor"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="default">
        <EnumerationDomain name="enum">
          <Entry value="0" text="ParaViz" />
          <Entry value="1" text="ZBuffer" />
          <Entry value="2" text="IceT" />
        </EnumerationDomain>
        <Documentation>
          How the ranks' images are composited. ParaViz (default): by visibility rank of each
          rank's box, color only, no depth buffer, no data redistribution; needs spatially
          partitioned data (falls back to IceT with a warning otherwise). ZBuffer: the global
          Z-buffer tree of the ParaViz paper (color and depth per pixel, nearer wins), for
          comparison; works with any data distribution. IceT: ParaView's own IceT compositing,
          untouched (it may redistribute points with a k-d tree for Point Gaussian).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Exchange"
                         command="SetExchange"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tree" />
          <Entry value="1" text="Swap" />
          <Entry value="2" text="Auto" />
          <Entry value="3" text="Direct" />
        </EnumerationDomain>
        <Documentation>
          How the ParaViz and ZBuffer compositors bring the ranks' partial images together.
          Tree: the paper's reduction tree, everything funnels into one rank in log P steps.
          Swap: a visibility-ordered binary swap, every rank ends with a piece of the final
          image, then one gather. Direct (ParaViz compositor; ZBuffer runs Swap): a coverage
          scan in visibility order, then every rank sends the root only the pixels it shows,
          so each final pixel travels once. Auto (default, chosen per frame): Tree below 4
          ranks; from 4 ranks on Direct for the ParaViz compositor, and for ZBuffer Swap when
          every rank has something in view and the image is large enough, else Tree.
          The image is the same; the statistics' "exchange" says which ran.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OcclusionMasks"
                         command="SetOcclusionMasks"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Occlusion-aware sending (ParaViz compositor only): before a group of ranks behind
          sends its pixels to a group in front, the front group sends a coverage mask of the
          pixels it already fills, and only the uncovered pixels travel. Same image, fewer pixels
          sent, one small message more per step ("mask_bytes" in the statistics). Off by default.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SkipHiddenBoxes"
                         command="SetSkipHiddenBoxes"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          ParaViz compositor: a rank whose every drawable pixel the nearer ranks (in visibility
          order) already fill with opaque pixels this frame skips its rendering and readback,
          as the ranks outside the view frustum do. The ranks send such a rank their opaque
          pixels over its rectangle; a rank that was hidden last frame waits for them before
          drawing. The same image; "hidden", "hidden_late" and "render_skipped" in the
          statistics. On by default.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PasteNonEmptyRectangleOnly"
                         command="SetPasteNonEmptyRectangleOnly"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          ParaViz and ZBuffer compositors: paste the final image and run the antialiasing pass
          (FXAA) only inside the rectangle that holds its non-empty pixels; the rest of the
          view is the cleared background, which FXAA leaves as it is. The same picture; with a
          software renderer (Mesa's llvmpipe) FXAA over a whole 1024 x 768 view takes about
          35 ms. Off: the whole view, as ParaView's IceT path does ("pixels_pasted" in the
          statistics).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExactTranslucency"
                         command="SetExactTranslucency"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Blend translucent geometry exactly (on by default): depth peeling goes on until a
          pass finds no layer left (each pass peels the nearest and the farthest layer), so
          every layer of every pixel is blended in depth order. Each rank's sub-image is then
          exact for its box, and the ParaViz compositor's blend of them in visibility order
          equals a one-rank render. Off: at most "Maximum Number Of Peels" passes (the Render
          View's property, 4 by default), faster for deep scenes, but the layers left over are
          blended unsorted, and how many are left depends on the number of ranks.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EffectiveCompositor"
                         command="GetEffectiveCompositor"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0">
        <SimpleIntInformationHelper />
        <EnumerationDomain name="enum">
          <Entry value="0" text="ParaViz" />
          <Entry value="1" text="ZBuffer" />
          <Entry value="2" text="IceT" />
        </EnumerationDomain>
        <Documentation>
          The compositor used for the next frame on this process: IceT when ParaViz was asked
          for but the data is not spatially partitioned one box per rank. On a client connected
          to a server read the compositor from LastFrameStatistics instead.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LastFrameStatistics"
                            command="GetLastFrameStatistics"
                            information_only="1"
                            number_of_elements="1">
        <SimpleStringInformationHelper />
        <Documentation>
          Statistics of the last composited frame as "key=value" pairs: frame, compositor, ranks,
          width, height, partition, render_s, composite_s, exchange_s, merge_s (maxima over the
          ranks, seconds), bytes_sent, bytes_received, messages, pixels_merged (totals over the
          ranks), order (the ranks front to back), exchange ("tree", "swap" or "direct"),
          mask_bytes, the ghosts (ghost_atoms, ghost_exchange_s; also in IceT mode), the ranks
          that drew (rendered) and where the frame's time went (sync_s, capture_s, span_s,
          statistics_s, paste_s, display_s, frame_s, view_render_s; every key in
          docs/plugin.md). In client-server mode the client asks the render-server root.
          Python: paraviz.GetFrameStatistics(view).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PartitionStatus"
                            command="GetPartitionStatus"
                            information_only="1"
                            number_of_elements="1">
        <SimpleStringInformationHelper />
        <Documentation>
          Where the boxes of the ranks came from at the last update ("metadata PxxPyxPz" or
          "bounds PxxPyxPz"), or why the data cannot be ordered ("invalid: ..."). Filled on the
          processes that composite (pvbatch root; the server root in client-server mode).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrameStatistics"
                            label="Frame Statistics"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="default">
        <Hints>
          <Widget type="multi_line" />
        </Hints>
        <Documentation>
          Read-only: the statistics of the last frame, one "key=value" pair per line (the keys
          of LastFrameStatistics). The view sets it on the client after every render (in
          client-server mode it asks the render-server root); it has no command, so typing into
          the field changes nothing and the next render replaces the text. Select and copy it
          from the Properties panel.
        </Documentation>
      </StringVectorProperty>
      <PropertyGroup label="ParaViz">
        <Property name="Compositor" />
        <Property name="Exchange" />
        <Property name="OcclusionMasks" />
        <Property name="SkipHiddenBoxes" />
        <Property name="PasteNonEmptyRectangleOnly" />
        <Property name="ExactTranslucency" />
        <Property name="FrameStatistics" />
      </PropertyGroup>
    </ParaVizRenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
